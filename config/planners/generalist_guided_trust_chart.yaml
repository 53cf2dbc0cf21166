# The guided generalist trusting the chart: its route goes round every charted land
# cell (the model's own setting), the best choice when the chart is known to be right;
# generalist_guided.yaml is the same model for charts that may be outdated.
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
revisit_limit: 2   # at a cell visited more than twice, the route's move: no endless cycle
                   # (docs/generalisation.md, "Cycles"; chosen on the training charts, tools/tune_revisit_limit.sh)
route_tie_tolerance: 0   # as the shipped generalist configs: the network chooses among the route's
route_tie_break: goal_bearing   # equally short moves, the route breaking its ties by the goal bearing
route_unseen_land_cost: 0
