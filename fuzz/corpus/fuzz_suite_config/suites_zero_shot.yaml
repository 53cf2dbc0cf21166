# The zero-shot suite: every planner on charts that no training config touches (kornati
# and the held-out GSHHG coasts), in all three knowledge modes, 100 seeded pairs 2-8 km
# apart per chart and mode, step limit 400. On the degree grids of these charts
# (config/charts/degree/), where the README's zero-shot tables were made;
# zero_shot_utm.yaml runs the same on the shipped UTM charts.
#   usv suite --config config/suites/zero_shot.yaml --out runs/zero_shot
episodes: 100
seed: 1
scenarios:
  - ../scenarios/heldout/kornati_random.yaml
  - ../scenarios/heldout/turku_random.yaml
  - ../scenarios/heldout/sibenik_random.yaml
  - ../scenarios/heldout/firth_of_lorn_random.yaml
  - ../scenarios/heldout/penobscot_random.yaml
  - ../scenarios/heldout/bergen_random.yaml
  - ../scenarios/heldout/chiloe_random.yaml
knowledge:
  - {mode: known}
  - {mode: partial, seed: 7, phantom_land: 4, uncharted_islands: 3, uncharted_rocks: 10,
     coastline_shift_cells: 1, unknown_regions: 2}
  - {mode: unknown}
planners:
  astar: ../planners/astar.yaml
  dstar_lite: ../planners/dstar_lite.yaml
  dstar_lite_soft_chart: ../planners/dstar_lite_soft_chart.yaml
  dstar_lite_learned_chart: ../planners/dstar_lite_learned_chart.yaml
  greedy: ../planners/greedy.yaml
  generalist: ../planners/generalist.yaml
  generalist_guided: ../planners/generalist_guided.yaml
  generalist_guided_trust_chart: ../planners/generalist_guided_trust_chart.yaml
  generalist_guided_fixed_price: ../planners/generalist_guided_fixed_price.yaml
picture: generalist_guided
baseline: dstar_lite   # every other planner against it, pair by pair (McNemar, path difference)
