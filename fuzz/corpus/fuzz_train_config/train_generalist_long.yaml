# The shipped pure generalist (models/generalist.safetensors): radar and memory, no chart.
# The 1e6-step model of config/train/generalist.yaml (itself continued from the 4e6-step
# guided generalist) continued for 1e7 env steps on the 16 real charts of the wide scenario and 24
# generated archipelagos, with both step sizes decayed linearly to 0 so that the last
# updates settle instead of wandering. ~45 min on an idle core (3,700 steps/s, Dec 22).
# tools/train_generalists.sh runs the four stages in order and passes each the model of
# the one before (--init-from); by hand:
#   usv train --config config/train/generalist_long.yaml --init-from runs/generalists/pure_1e6/model.safetensors \
#     --checkpoint-every 500000 --out runs/generalists/pure      (again with --resume DIR to continue)
# The held-out charts (config/charts/heldout/, kornati) appear in no training config.
algorithm: ppo
scenario: scenario.yaml
init_from: ../../runs/generalists/pure_1e6/model.safetensors   # stage 3 of tools/train_generalists.sh
seed: 1
total_steps: 10000000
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
convergence:
  window: 200
  band: 0.1
