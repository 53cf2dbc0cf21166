# Experiment 4 as a zero-shot test: CNN-PPO with the egocentric observation trained on
# three charts at once (../scenarios/three_charts_random.yaml), random start/goal pairs,
# Table 2's PPO settings. Then run it on the unseen Kornati chart:
#   usv train --config config/train/cnn_ppo_three_charts.yaml --out runs/cnn_ppo_three_charts
#   usv eval --scenario config/scenarios/kornati_random.yaml --planner-config PLANNER.yaml
# (PLANNER.yaml: {type: policy, model: runs/cnn_ppo_three_charts/model.safetensors}).
algorithm: ppo
scenario: scenario.yaml
seed: 1
total_steps: 300000
threads: 2
observation:
  mode: egocentric     # radar image (if sensing), goal direction and distance
  sensing: true        # the radar image goes through the conv front end
network:
  conv_channels: [8, 8]  # 3x3 kernels, stride 1, padding 1 (paper Table 1, made small)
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
