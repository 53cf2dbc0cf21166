# The greedy planner (see README "Planners").
plugin: greedy
