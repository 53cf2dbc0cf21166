# The dijkstra planner (see README "Planners").
plugin: dijkstra
