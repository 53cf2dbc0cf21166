# D* Lite (config/planners/dstar_lite.yaml) choosing among the moves its search finds equally
# short the one whose heading is nearest the bearing to the goal, not the lowest action index:
# the stronger classical yardstick in unknown and partial mode (docs/generalisation.md,
# "Choosing among the route's equals").
plugin: dstar_lite
tie_break: goal_bearing
