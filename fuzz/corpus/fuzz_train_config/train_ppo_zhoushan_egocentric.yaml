# Variant of ppo_zhoushan.yaml with the egocentric observation and the soft r1
# (../experiments/exp1_zhoushan_fixed_soft_r1.yaml); used by ../experiments/exp5_egocentric.yaml.
# Experiment 5 baseline (PAPER.md): vanilla PPO, no sensing (an MLP on the scalar features
# only), on the Experiment 1 scene (../experiments/exp1_zhoushan_fixed.yaml).
# PPO settings from the paper's Table 2 (actor lr 1e-4, critic lr 3e-4, gamma 0.99,
# batch 1500 = 10 envs x 150 steps, 3e5 steps, clip 0.2); the rest CleanRL's defaults.
#   usv train --config config/train/ppo_zhoushan.yaml --out runs/ppo_zhoushan
algorithm: ppo
scenario: scenario.yaml
seed: 1
total_steps: 300000
threads: 2
observation:
  mode: egocentric     # radar image (if sensing), goal direction and distance
  sensing: false       # zero sensing range: the network sees no obstacles
network:
  conv_channels: []
  hidden: [64, 64]
  activation: tanh
ppo:
  n_envs: 10
  n_steps: 150
  epochs: 10
  minibatches: 4
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  entropy_coef: 0.01
  value_coef: 0.5
  max_grad_norm: 0.5
  actor_lr: 1.0e-4
  critic_lr: 3.0e-4
  anneal_lr: false
  normalize_advantages: true
  reward_scale: 0.02   # the critic sees returns of about +-6, not +-300 (common/rl/README.md)
convergence:
  window: 50
  band: 0.1
