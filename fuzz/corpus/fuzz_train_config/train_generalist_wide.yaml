# A variant of the pure generalist that was tried (common/rl/README.md, "What was tried"):
# the same continued training on 16 real charts (the 4 of the generalists plus the 12
# GSHHG coasts of config/charts/train/). It did no better (99.0 % / 1.174 in unknown mode,
# seed 1). config/train/generalist.yaml is the shipped one.
#
# The pure generalist: radar and memory, no chart. The guided generalist's network,
# continued with `chart_prior: false` (here on more charts): its memory starts
# all unknown and the chart node's chart is never read, so the route channel is D* Lite
# on what the radar has shown this episode (unknown cells assumed free), the way a
# navigator without a chart plans. The held-out charts (config/charts/heldout/, kornati)
# appear in no training config.
#   usv train --config config/train/generalist_guided.yaml --out runs/generalist_guided
#   cp runs/generalist_guided/model.safetensors models/generalist_guided.safetensors
#   usv train --config config/train/generalist_wide.yaml --out runs/generalist_wide
# (A pure model without the route channel, config/train/generalist_no_route.yaml, reaches
# 81.6 % in unknown mode: README, "Generalisation".)
algorithm: ppo
scenario: scenario.yaml
init_from: ../../models/generalist_guided.safetensors
seed: 1
total_steps: 1000000
threads: 1
observation:
  mode: belief          # egocentric crop of the episode's belief map (common/rl/README.md)
  sensing: true
  crop_radius: 7        # 15 x 15 cells
  guided: true          # the route channel, planned on the memory alone
  route_lookahead: 6
  coarse_scale: 4       # and the same memory in 4x4-cell blocks: 60 x 60 cells
  chart_prior: false    # the memory starts all unknown: the chart is never read
network:
  conv_channels: [16, 32]
  conv_stride: 2        # 15x15 -> 8x8 -> 4x4
  hidden: [64, 64]
  activation: tanh
shaping:
  geodesic_per_cell: 1.0     # potential-based, on the true geodesic distance (cannot be gamed by loops)
  path_length_per_cell: 1.0  # and a cost per cell sailed
# The chart is never read, so every knowledge mode is the same episode to this model.
knowledge:
  - {mode: unknown}
generated:
  count: 24
  seed: 100
  chart: {width: 140, height: 110, resolution_m: 250, land_share: 0.3, channels: 3, bays: 4, rocks: 20}
ppo:
  n_envs: 16
  n_steps: 128
  epochs: 4
  minibatches: 4
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  entropy_coef: 0.01
  value_coef: 0.5
  max_grad_norm: 0.5
  actor_lr: 1.0e-4      # continued training: smaller steps than from scratch
  critic_lr: 3.0e-4
  reward_scale: 0.02
convergence:
  window: 200
  band: 0.1
