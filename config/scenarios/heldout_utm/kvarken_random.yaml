# HELD OUT (config/charts/heldout/README.md): for zero-shot evaluation only; no training
# config may name this scenario or its chart. The rules and reward of kornati_random.yaml:
# 250 m cells, where the 500 m radar gives a 5x5 image.
chart: ../../charts/heldout/kvarken.yaml
episodes: 20
seed: 1
step_limit: 400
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
