# The guided generalist: CNN-PPO over memory plus the believed chart's D* Lite route on
# the belief map (config/train/generalist_guided_long.yaml, stage 2 of
# tools/train_generalists.sh, regenerates it).
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
# Its route treats charted land that no scan has shown as a prior, not a wall (32 per
# cell, as config/planners/dstar_lite_soft_chart.yaml): charts are often outdated. On a
# chart known to be right, generalist_guided_trust_chart.yaml sails ~2 % shorter.
route_unseen_land_cost: 32
