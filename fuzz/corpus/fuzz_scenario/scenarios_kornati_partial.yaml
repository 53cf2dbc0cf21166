# kornati_random.yaml with an outdated chart: the USV moves on the true Kornati chart plus
# uncharted rocks; planners get a believed chart with every perturbation on at moderate
# strength (see common/knowledge/README.md). Draw it: build/bin/usv knowledge --scenario
# config/scenarios/kornati_partial.yaml -o kornati_partial.png
chart: chart.yaml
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
knowledge:
  mode: partial
  seed: 7
  phantom_land: 4          # discs of charted land that is not there
  phantom_radius_cells: 2
  uncharted_islands: 3     # real islands of <= 60 cells the chart does not show
  max_island_cells: 60
  uncharted_rocks: 10      # real rocks of 1-3 cells in open water, not charted
  rock_max_cells: 3
  coastline_shift_cells: 1 # charted land one cell wider than the real land
  unknown_regions: 2       # discs the chart marks unknown
  unknown_radius_cells: 8
