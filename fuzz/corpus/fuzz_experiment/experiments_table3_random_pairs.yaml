# The paper's Table 3 where sensing matters: CNN-PPO, PPO without sensing, DQN and
# discrete SAC on random start/goal pairs over three real charts, 3 seeds. The zero-shot
# column (kornati, unseen) comes from tools/table3.sh, which runs this file first.
#   usv train --experiment config/experiments/table3_random_pairs.yaml --out runs/table3
runs:
  - {name: CNN-PPO, config: ../train/table3/cnn_ppo.yaml}
  - {name: PPO, config: ../train/table3/ppo.yaml}
  - {name: DQN, config: ../train/table3/dqn.yaml}
  - {name: SAC, config: ../train/table3/sac.yaml}
seeds: [1, 2, 3]
