# Training scenario of the pure generalist (config/train/generalist.yaml): random pairs
# on the generalists' four real charts plus twelve GSHHG coasts made with `usv chart make`
# (config/charts/train/README.md), so that fjords, skerries and sounds of many kinds are
# in training. None of them is a held-out chart (config/charts/heldout/, kornati); a test
# checks that. The straight-line r1 is off: the trainer's potential-based shaping on the
# true geodesic distance replaces it (common/rl/README.md).
charts:
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
  - chart.yaml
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
