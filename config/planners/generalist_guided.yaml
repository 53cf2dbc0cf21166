# The guided generalist: CNN-PPO over memory plus the believed chart's D* Lite route on
# the belief map (config/train/generalist_guided_long.yaml, stage 2 of
# tools/train_generalists.sh, regenerates it).
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
