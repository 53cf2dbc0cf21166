# The zero-shot suite on the shipped UTM charts (config/charts/kornati.yaml and
# config/charts/heldout/, remade from the degree grids by tools/remake_charts_utm.sh:
# square cells in metres, the same waters and cell sizes):
# the same planners, modes, pairs rule and step limit as config/suites/zero_shot.yaml.
#   usv suite --config config/suites/zero_shot_utm.yaml --out runs/zero_shot_utm
episodes: 100
seed: 1
scenarios:
  - ../scenarios/heldout_utm/kornati_random.yaml
  - ../scenarios/heldout_utm/turku_random.yaml
  - ../scenarios/heldout_utm/sibenik_random.yaml
  - ../scenarios/heldout_utm/firth_of_lorn_random.yaml
  - ../scenarios/heldout_utm/penobscot_random.yaml
  - ../scenarios/heldout_utm/bergen_random.yaml
  - ../scenarios/heldout_utm/chiloe_random.yaml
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
