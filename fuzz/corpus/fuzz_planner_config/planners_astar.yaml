# The astar planner (see README "Planners").
plugin: astar
