# Training config of the shipped model models/cnn_ppo_zhoushan.safetensors. Regenerate:
#   usv train --config models/cnn_ppo_zhoushan.yaml --out runs/cnn_ppo_zhoushan
#   cp runs/cnn_ppo_zhoushan/model.safetensors models/cnn_ppo_zhoushan.safetensors
#   cp runs/cnn_ppo_zhoushan/summary.json models/cnn_ppo_zhoushan.summary.json
# CNN-PPO with Table 2's settings on the Experiment 1 start/goal, but with the egocentric
# observation (radar image + goal direction and distance) and the softer r1 of
# ../config/experiments/exp1_zhoushan_fixed_soft_r1.yaml. The paper's own observation
# (own cell / chart size) cannot resolve single cells near the goal (one cell = 0.006 of
# the input range), and the learner circles round the goal instead of entering it.
# 3e5 steps (Table 2).
algorithm: ppo
scenario: ../config/experiments/exp1_zhoushan_fixed_soft_r1.yaml
seed: 1
total_steps: 300000
threads: 2
observation:
  mode: egocentric
  sensing: true
network:
  conv_channels: [8, 8]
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
  reward_scale: 0.02
convergence:
  window: 50
  band: 0.1
