# A fourth set of held-out coasts, made on Dec 25 2026 (config/charts/heldout/README.md, "Fresh
# coasts II"): six coasts no session had run a planner on, chosen and committed together with
# the validation coasts (config/suites/validation.yaml) before either was run, so that a setting
# chosen on the validation coasts is reported here on waters the choice never saw. The same
# planners, modes, pairs rule and step limit as config/suites/zero_shot.yaml.
#   usv suite --config config/suites/zero_shot_fresh2.yaml --out runs/zero_shot_fresh2
episodes: 100
seed: 1
scenarios:
  - ../scenarios/heldout_utm/kvarken_random.yaml
  - ../scenarios/heldout_utm/ketchikan_random.yaml
  - ../scenarios/heldout_utm/chonos_random.yaml
  - ../scenarios/heldout_utm/hauraki_random.yaml
  - ../scenarios/heldout_utm/blekinge_random.yaml
  - ../scenarios/heldout_utm/elaphiti_random.yaml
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
