# The shipped guided generalist (models/generalist_guided.safetensors): the 4e6-step model
# of config/train/generalist_guided.yaml continued for 3e6 steps on the 16 real charts of
# the wide scenario and the 24 archipelagos, every knowledge mode, with both step sizes
# decaying linearly to 0 (what settled the pure generalist's paths too). ~23 min on an idle
# core. Stage 2 of tools/train_generalists.sh, which passes it stage 1's model; by hand:
#   usv train --config config/train/generalist_guided_long.yaml \
#     --init-from runs/generalists/guided_4e6/model.safetensors --out runs/generalists/guided
# The held-out charts (config/charts/heldout/, kornati) appear in no training config.
algorithm: ppo
scenario: scenario.yaml
init_from: ../../runs/generalists/guided_4e6/model.safetensors   # stage 1 of tools/train_generalists.sh
seed: 1
total_steps: 3000000
threads: 1
observation:
  mode: belief          # egocentric crop of the episode's belief map (common/rl/README.md)
  sensing: true
  crop_radius: 7        # 15 x 15 cells
  guided: true
  route_lookahead: 6
  coarse_scale: 4      # and the same memory in 4x4-cell blocks: 60 x 60 cells
network:
  conv_channels: [16, 32]
  conv_stride: 2        # 15x15 -> 8x8 -> 4x4
  hidden: [64, 64]
  activation: tanh
shaping:
  geodesic_per_cell: 1.0   # potential-based, on the true geodesic distance (cannot be gamed by loops)
  path_length_per_cell: 1.0  # and a cost per cell sailed: a move off the shortest path costs what it adds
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
  actor_lr: 1.0e-4      # continued training: smaller steps than from scratch
  critic_lr: 3.0e-4
  anneal_lr: true
  reward_scale: 0.02
convergence:
  window: 200
  band: 0.1
