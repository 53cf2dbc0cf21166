# The paper's Experiment 4 made a zero-shot test (PAPER.md, "generalisation"): train on
# three real charts with random start/goal pairs, then run on a chart never seen in
# training (kornati_random.yaml). Episode j of training env i runs on chart (i + j) mod 3.
# All three charts have 250 m cells, so a 500 m radar gives every one the same 5x5 image;
# the soft r1 of ../experiments/exp1_zhoushan_fixed_soft_r1.yaml (the paper's r1 pays for
# zigzags, common/rl/README.md).
charts:
  - chart.yaml
  - chart.yaml
  - chart.yaml
episodes: 20
seed: 1
step_limit: 200
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 500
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
  mode: random
  min_separation_m: 2000
  max_separation_m: 8000
