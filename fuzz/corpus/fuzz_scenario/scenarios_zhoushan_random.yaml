# Random start/goal pairs on the paper's Zhoushan chart, at least 3 km apart, with
# the paper's radar (153 m) and reward. Used by the demo and the integration tests.
chart: chart.yaml
episodes: 5
seed: 1
step_limit: 400
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 153
  off_chart_as_obstacle: true
reward:
  closer: 5
  not_closer: -7
  collision: -5
  idle: -0.002
  goal: 100
  terminal_penalty: -5
  goal_tolerance_cells: 0.1
start_goal:
  mode: random
  min_separation_m: 3000
