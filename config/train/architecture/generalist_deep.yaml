# Architecture measurement (docs/generalisation.md, "Architectures"): the pure generalist's first stage,
# config/train/generalist.yaml, with every setting the same but the DEEPER conv stack (conv [16, 32, 64]),
# continued from generalist_guided_deep.yaml's 4e6-step model as the shipped one continues the shipped first stage.
#   usv train --config config/train/architecture/generalist_deep.yaml --out runs/architecture/deep/pure_1e6
algorithm: ppo
scenario: ../../scenarios/generalist_train.yaml
init_from: ../../../runs/architecture/deep/guided_4e6/model.safetensors   # generalist_guided_deep.yaml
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
  conv_channels: [16, 32, 64]
  conv_stride: 2        # 15x15 -> 8x8 -> 4x4 -> 2x2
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
