# Training scenario of the generalists (config/train/generalist*.yaml): random pairs on
# several real charts; the held-out charts (config/charts/heldout/, kornati) are not
# here. The straight-line r1 is off (closer/not_closer 0): the trainer's potential-based
# shaping on the true geodesic distance replaces it (common/rl/README.md).
charts:
  - ../charts/degree/hongkong.yaml
  - ../charts/degree/stockholm.yaml
  - ../charts/degree/sanjuan.yaml
  - ../charts/degree/zhoushan_archipelago.yaml
episodes: 20
seed: 11
step_limit: 400
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 500
  off_chart_as_obstacle: true
reward:
  closer: 0
  not_closer: 0
  collision: -5
  idle: -0.002
  goal: 100
  terminal_penalty: -5
  goal_tolerance_cells: 0.1
start_goal:
  mode: random
  min_separation_m: 2000
  max_separation_m: 8000
