# The validation coasts (config/charts/validation/README.md): six real coasts that no training
# config touches and on which no reported table is made. Planner settings of the learned
# planners are chosen here (tools/tune_policy_setting.sh with TUNE_ON=validation), so that the
# held-out suites stay unseen by every choice. The same planners, modes, pairs rule and step
# limit as config/suites/zero_shot.yaml, suite seed 5.
#   usv suite --config config/suites/validation.yaml --out runs/validation
episodes: 100
seed: 5
scenarios:
  - ../scenarios/validation/stavanger_random.yaml
  - ../scenarios/validation/iroise_random.yaml
  - ../scenarios/validation/connemara_random.yaml
  - ../scenarios/validation/vainameri_random.yaml
  - ../scenarios/validation/kujukushima_random.yaml
  - ../scenarios/validation/helgeland_random.yaml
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
