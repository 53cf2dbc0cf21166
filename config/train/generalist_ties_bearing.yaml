# Measured, not shipped (docs/generalisation.md, "Validation coasts, and the goal-bearing route
# shipped"): generalist_ties.yaml with the route the network is shown breaking its ties by the
# goal bearing (observation.route_tie_break), as the shipped planner configs run it. The pure
# generalist continued for 3e6 steps with its moves sampled, and learnt, only among those its
# route finds equally short (ppo.route_ties), the set the shipped planner config lets it choose
# from (route_tie_tolerance: 0): usv train --config config/train/generalist_ties.yaml --out
# runs/ties_seed1 (~13 min on an idle core); this one: --out runs/ties_bearing_seed1.
algorithm: ppo
scenario: ../scenarios/generalist_train_wide.yaml
init_from: ../../models/generalist.safetensors   # the shipped pure generalist
seed: 1
total_steps: 3000000
threads: 1
observation:
  mode: belief
  sensing: true
  crop_radius: 7
  guided: true
  route_lookahead: 6
  coarse_scale: 4
  chart_prior: false
  route_tie_break: goal_bearing
network:
  conv_channels: [16, 32]
  conv_stride: 2
  hidden: [64, 64]
  activation: tanh
shaping:
  geodesic_per_cell: 1.0
  path_length_per_cell: 1.0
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
  actor_lr: 1.0e-4
  critic_lr: 3.0e-4
  anneal_lr: true
  reward_scale: 0.02
  route_ties: true
convergence:
  window: 200
  band: 0.1
