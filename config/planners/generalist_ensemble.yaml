# The pure generalist (generalist.yaml) as an ensemble of its 3 training seeds: one memory
# and route, the three networks' outputs averaged before the argmax (docs/generalisation.md, "Ensembles").
# Twice the decision time of one model; as good as D* Lite in unknown mode, not better.
plugin: policy
model: ../../models/generalist.safetensors
ensemble: [../../models/seeds/generalist_seed2.safetensors, ../../models/seeds/generalist_seed3.safetensors]
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
revisit_limit: 2   # at a cell visited more than twice, the route's move: no endless cycle
                   # (docs/generalisation.md, "Cycles"; chosen on the training charts, tools/tune_revisit_limit.sh)
route_tie_tolerance: 0   # as the shipped generalist configs: the network chooses among the route's
route_tie_break: goal_bearing   # equally short moves, the route breaking its ties by the goal bearing
