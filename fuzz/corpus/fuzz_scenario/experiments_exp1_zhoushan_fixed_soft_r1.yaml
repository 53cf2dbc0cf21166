# The Experiment 1 scene (exp1_zhoushan_fixed.yaml: same chart, start, goal, radar and
# step limit) with a softer r1: +1 closer / -1.5 otherwise instead of the paper's +5 / -7.
# With the paper's r1 a zigzag pays +5 per extra step, so learners reach the goal by a
# path twice the optimum (or loop until the step limit); here an extra step is worth at
# most +1, far less than the goal's +100, while crashing still costs more than wandering
# (common/rl/README.md, "The paper's reward on this grid"). The shipped model
# (models/cnn_ppo_zhoushan.*) is trained on it.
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
    - {start: [120, 61], goal: [162, 57]}
