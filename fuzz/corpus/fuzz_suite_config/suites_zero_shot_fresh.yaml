# A second held-out suite, made on Dec 22 2026 after every shipped model was trained and
# frozen: six coasts no session had looked at before (config/charts/heldout/README.md, "Fresh
# coasts"), made by `usv chart make` on UTM grids of 250 m cells. The same planners, modes,
# pairs rule and step limit as config/suites/zero_shot.yaml.
#   usv suite --config config/suites/zero_shot_fresh.yaml --out runs/zero_shot_fresh
episodes: 100
seed: 1
scenarios:
  - ../scenarios/heldout_utm/lofoten_random.yaml
  - ../scenarios/heldout_utm/sitka_random.yaml
  - ../scenarios/heldout_utm/bay_of_islands_random.yaml
  - ../scenarios/heldout_utm/whitsundays_random.yaml
  - ../scenarios/heldout_utm/halong_random.yaml
  - ../scenarios/heldout_utm/gothenburg_random.yaml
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
