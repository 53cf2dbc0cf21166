# The unseen chart of the zero-shot test (three_charts_random.yaml trains on hongkong,
# stockholm and sanjuan): the Kornati islands at 200 m cells, where the same 500 m radar
# also gives a 5x5 image. Same rules and reward as the training scenario.
chart: ../../charts/kornati.yaml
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
