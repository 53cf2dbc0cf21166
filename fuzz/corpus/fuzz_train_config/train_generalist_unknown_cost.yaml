# Measured, not shipped (docs/generalisation.md, "Unknown cells at a price"): a pure generalist continued for
# 3e6 steps with its route pricing unknown cells at 2 per cell (route_unknown_cost: 2,
# planning::RouteCosts::unknown), the price at which D* Lite's unknown-mode mean path was
# shortest on the training charts (tools/tune_unknown_cost.sh). tools/unknown_cost_seeds.sh
# trains it from each seed's shipped model (--init-from; init_from below is seed 1's), ~13 min
# per seed on an idle core, and runs it on the held-out pair sets.
algorithm: ppo
scenario: scenario.yaml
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
  route_unknown_cost: 2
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
convergence:
  window: 200
  band: 0.1
