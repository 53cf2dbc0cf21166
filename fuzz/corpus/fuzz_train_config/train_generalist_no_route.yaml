# The first pure generalist, kept for comparison: memory only (belief-map crop, no route
# channel; the memory starts from the chart it is told). 81.6 % in unknown mode on the
# zero-shot suite; config/train/generalist.yaml replaced it.
# Trained on four real charts and 24 procedural archipelagos, each in all three
# knowledge modes (known, an outdated chart, nothing known): 84 training worlds. The
# held-out charts (config/charts/heldout/, kornati) appear in no training config.
#   usv train --config config/train/generalist_no_route.yaml --out runs/generalist_no_route
algorithm: ppo
scenario: scenario.yaml
seed: 1
total_steps: 4000000
threads: 1
observation:
  mode: belief          # egocentric crop of the episode's belief map (common/rl/README.md)
  sensing: true
  crop_radius: 7        # 15 x 15 cells
  guided: false
  route_lookahead: 6
  coarse_scale: 4      # and the same memory in 4x4-cell blocks: 60 x 60 cells
network:
  conv_channels: [16, 32]
  conv_stride: 2        # 15x15 -> 8x8 -> 4x4
  hidden: [64, 64]
  activation: tanh
shaping:
  geodesic_per_cell: 1.0   # potential-based, on the true geodesic distance (cannot be gamed by loops)
knowledge:
  - {mode: known}
  - {mode: partial, seed: 5, phantom_land: 4, uncharted_islands: 3, uncharted_rocks: 15,
     coastline_shift_cells: 1, unknown_regions: 2}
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
  actor_lr: 3.0e-4
  critic_lr: 1.0e-3
  reward_scale: 0.02
convergence:
  window: 200
  band: 0.1
