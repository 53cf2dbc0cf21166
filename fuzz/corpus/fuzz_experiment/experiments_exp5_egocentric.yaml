# Experiment 5 with our observation and reward (not the paper's): egocentric state and
# the soft r1 of exp1_zhoushan_fixed_soft_r1.yaml, on the Experiment 1 start/goal. The
# paper-faithful exp5.yaml is dominated by the reward's zigzag exploit (common/rl/README.md).
#   usv train --experiment config/experiments/exp5_egocentric.yaml --out runs/exp5_egocentric
runs:
  - {name: CNN-PPO, config: ../train/cnn_ppo_zhoushan_egocentric.yaml}
  - {name: PPO, config: ../train/ppo_zhoushan_egocentric.yaml}
  - {name: DQN, config: ../train/dqn_zhoushan_egocentric.yaml}
  - {name: SAC, config: ../train/sac_zhoushan_egocentric.yaml}
seeds: [1, 2, 3]
