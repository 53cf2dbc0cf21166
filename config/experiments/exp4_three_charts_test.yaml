# Experiment 4 (PAPER.md): CNN-PPO trained on three charts (config/train/cnn_ppo_three_charts.yaml:
# hongkong, stockholm, sanjuan, 250 m cells, 500 m radar, a 5x5 radar image), then tested on a
# chart it did not train on. The paper tests as in Experiment 2 (a new goal on the Zhoushan
# chart); at Zhoushan's 102 m cells this model's radar image would not fit, so the test is a
# fixed pair on zhoushan_archipelago (300 m cells) with a 600 m radar, which gives the same
# 5x5 image: A* 20.8 km, 54 moves. (29.905405 N 122.264063 E to 30.040541 N 122.389063 E;
# (100, 20) -> (140, 70) on the degree grid.)
#   tools/paper_experiments.sh 4
chart: ../charts/zhoushan_archipelago.yaml
episodes: 5
seed: 1
step_limit: 150
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 600
  off_chart_as_obstacle: true
reward:
  closer: 1
  not_closer: -1.5
  collision: -5
  idle: -0.002
  goal: 100
  terminal_penalty: -5
  goal_tolerance_cells: 0.1
start_goal:
  mode: fixed
  pairs:
    - {start: [101, 21], goal: [142, 71]}
