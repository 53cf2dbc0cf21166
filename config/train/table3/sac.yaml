# Table 3 where sensing matters (sac): random start/goal pairs over three real charts
# (hongkong, stockholm, sanjuan; ../../scenarios/three_charts_random.yaml: soft r1, 500 m
# radar, a 5x5 image on 250 m cells), egocentric observation. Run all four over 3 seeds and
# their zero-shot test on the unseen kornati chart with tools/table3.sh.
algorithm: sac
scenario: ../../scenarios/three_charts_random.yaml
seed: 1
total_steps: 500000
observation:
  mode: egocentric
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
