# Variant of dqn_zhoushan.yaml with the egocentric observation and the soft r1
# (../experiments/exp1_zhoushan_fixed_soft_r1.yaml); used by ../experiments/exp5_egocentric.yaml.
# Experiment 5 baseline (PAPER.md): DQN on the Experiment 1 scene
# (../experiments/exp1_zhoushan_fixed.yaml), with the same radar image, conv front end
# and MLP as CNN-PPO. Settings after CleanRL's dqn.py; Double-DQN on.
#   usv train --config config/train/dqn_zhoushan.yaml --out runs/dqn_zhoushan
algorithm: dqn
scenario: scenario.yaml
seed: 1
total_steps: 300000
observation:
  mode: egocentric
  sensing: true
network:
  conv_channels: [8, 8]
  hidden: [64, 64]
  activation: tanh
dqn:
  n_envs: 4
  buffer_size: 50000
  learning_starts: 5000
  batch_size: 128
  train_frequency: 2        # one gradient step per 2 vec steps = 8 env steps
  target_update_interval: 500
  tau: 1.0
  learning_rate: 2.5e-4
  gamma: 0.99
  epsilon_start: 1.0
  epsilon_end: 0.05
  exploration_fraction: 0.5
  double_dqn: true
  huber_delta: 1.0
  max_grad_norm: 10.0
  log_interval: 1500
  reward_scale: 0.02
convergence:
  window: 50
  band: 0.1
