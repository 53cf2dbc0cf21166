# Table 3 where sensing matters (ppo): random start/goal pairs over three real charts
# (hongkong, stockholm, sanjuan; ../../scenarios/three_charts_random.yaml: soft r1, 500 m
# radar, a 5x5 image on 250 m cells), egocentric observation. Run all four over 3 seeds and
# their zero-shot test on the unseen kornati chart with tools/table3.sh.
algorithm: ppo
scenario: ../../scenarios/three_charts_random.yaml
seed: 1
total_steps: 500000
threads: 1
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
