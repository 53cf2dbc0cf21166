# The pure generalist: CNN-PPO over radar and memory (a belief-map crop), no route, no
# chart beyond what the chart node publishes (models/generalist.yaml regenerates it).
plugin: policy
model: ../../models/generalist.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
