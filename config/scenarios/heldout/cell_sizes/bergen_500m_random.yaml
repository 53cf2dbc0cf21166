# HELD OUT (config/charts/heldout/README.md): for zero-shot evaluation only; no training
# config may name this scenario or its chart. bergen_random.yaml's rules on a UTM grid of 500 m
# cells (config/suites/zero_shot_cell_sizes.yaml); radar 1000 m, two cells as on the 250 m grids (500 m
# would not see the diagonal neighbours).
chart: ../../../charts/heldout/cell_sizes/bergen_500m.yaml
episodes: 20
seed: 1
step_limit: 400
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 1000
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
