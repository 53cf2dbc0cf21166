# An experiment, not a shipped model: the shipped pure generalist (models/generalist.safetensors)
# continued for 2e6 env steps with ppo.imitation_coef, a cross-entropy term towards the
# oracle's moves (the first moves of the shortest routes on the TRUE chart, which the
# trainer knows and the learner never sees) on the states its own rollouts reach, beside
# the PPO surrogate: can a network taught where the true shortest route goes learn to
# leave its optimistic route where the unknown hides a dead end? README, "Imitating the
# oracle", has the answer as measured on the training charts. ~9 min on an idle core:
#   usv train --config config/train/generalist_imitation.yaml --out runs/imitation/pure_set
#   tools/tune_revisit_limit.sh build runs/imitation/tune 100 2 models/generalist_guided.safetensors \
#     runs/imitation/pure_set/model.safetensors
# The held-out charts (config/charts/heldout/, kornati) appear in no training config.
algorithm: ppo
scenario: scenario.yaml
init_from: ../../models/generalist.safetensors   # the shipped pure generalist
seed: 1
total_steps: 2000000
threads: 1
observation:
  mode: belief
  sensing: true
  crop_radius: 7
  guided: true
  route_lookahead: 6
  coarse_scale: 4
  chart_prior: false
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
  imitation_coef: 1.0
convergence:
  window: 200
  band: 0.1
