# Experiment 5 baseline (PAPER.md): discrete SAC (Christodoulou 2019) on the Experiment 1
# scene (../experiments/exp1_zhoushan_fixed.yaml), with the same radar image, conv front
# end and MLP as CNN-PPO. Settings after CleanRL's sac_atari.py, except the target
# entropy scale (0.3, not 0.89: see common/rl/include/usv/rl/train_config.hpp).
#   usv train --config config/train/sac_zhoushan.yaml --out runs/sac_zhoushan
algorithm: sac
scenario: scenario.yaml
seed: 1
total_steps: 300000
observation:
  mode: paper
  sensing: true
network:
  conv_channels: [8, 8]
  hidden: [64, 64]
  activation: tanh
sac:
  n_envs: 4
  buffer_size: 50000
  learning_starts: 5000
  batch_size: 128
  train_frequency: 2        # one gradient step per 2 vec steps = 8 env steps
  target_update_interval: 1
  tau: 0.005
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 3.0e-4
  gamma: 0.99
  alpha: 0.2
  autotune: true
  target_entropy_scale: 0.3
  max_grad_norm: 10.0
  log_interval: 1500
  reward_scale: 0.02
convergence:
  window: 50
  band: 0.1
