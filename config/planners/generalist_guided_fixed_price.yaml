# The guided generalist (generalist_guided.yaml) with a fixed price for charted land that no
# scan has shown: 32 per cell, whatever the scans show of the chart (the shipped config
# until Dec 22; README "Generalisation"). It reaches a pair or two more of kornati's long
# pairs in partial mode, by routes 0.02-0.09 of the optimum longer.
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
revisit_limit: 2   # at a cell visited more than twice, the route's move: no endless cycle
                   # (docs/generalisation.md, "Cycles"; chosen on the training charts, tools/tune_revisit_limit.sh)
route_tie_tolerance: 0   # as the shipped generalist configs: the network chooses among the route's
route_tie_break: goal_bearing   # equally short moves, the route breaking its ties by the goal bearing
route_unseen_land_cost: 32
