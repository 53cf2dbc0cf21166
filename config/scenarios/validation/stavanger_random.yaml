# VALIDATION (config/charts/validation/README.md): for choosing planner settings only; no
# training config may name this scenario or its chart, and no reported table is made on it.
# The rules and reward of the held-out scenarios (config/scenarios/heldout_utm/).
chart: ../../charts/validation/stavanger.yaml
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
