# Experiment 5 (PAPER.md, Table 3): the learners on one static scene, several seeds.
#   usv train --experiment config/experiments/exp5.yaml --out runs/exp5
# writes runs/exp5/results.md (mean ± std over seeds) and runs/exp5/curves.png.
# The scene is Experiment 1's (exp1_zhoushan_fixed.yaml, the paper's reward and state).
runs:
  - {name: CNN-PPO, config: ../train/cnn_ppo_zhoushan.yaml}
  - {name: PPO, config: ../train/ppo_zhoushan.yaml}
  - {name: DQN, config: ../train/dqn_zhoushan.yaml}
  - {name: SAC, config: ../train/sac_zhoushan.yaml}
seeds: [1, 2, 3]
