# HELD OUT: kornati_random.yaml on the degree grid of kornati (config/charts/degree/), on which
# the zero-shot suite's tables (config/suites/zero_shot.yaml) were made. Same rules and reward.
chart: ../../charts/degree/kornati.yaml
episodes: 20
seed: 1
step_limit: 400        # straight-line 2-8 km apart, but round Kornati's long islands the
                       # water route can be 70 km (350 cells): A* needs this much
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
