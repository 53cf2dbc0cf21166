# Experiment 2 (PAPER.md): generalisation to a new goal on the training chart. The Experiment 1
# scene of exp1_zhoushan_fixed_soft_r1.yaml (chart, start, radar, rewards, step limit) with the
# goal moved south-west, past the small islands: A* 4.37 km, 35 moves (Experiment 1: 42 moves).
# (29.841197 N 122.213245 E; (100, 25) on the degree grid.)
#   tools/paper_experiments.sh 2
chart: chart.yaml
episodes: 5
seed: 1
step_limit: 100
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 153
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
    - {start: [120, 61], goal: [101, 26]}
