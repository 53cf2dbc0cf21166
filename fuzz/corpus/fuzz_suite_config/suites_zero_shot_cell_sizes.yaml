# The zero-shot suite at other cell sizes: three held-out coasts remade by `usv chart make` on
# UTM grids of 125 m and 500 m cells (config/charts/heldout/cell_sizes/), beside the same coasts'
# 250 m UTM grids of zero_shot_utm.yaml. The generalists were trained on ~250 m cells only; their
# memory crop is in cells, so at 125 m it covers half the distance and at 500 m twice. The radar is
# 500 m (four cells) at 125 m and 1000 m (two cells, as at 250 m) at 500 m, where 500 m would not
# see the diagonal neighbours. 100 seeded pairs 2-8 km apart per chart and mode, step limit 400.
#   usv suite --config config/suites/zero_shot_cell_sizes.yaml --out runs/zero_shot_cell_sizes
episodes: 100
seed: 1
scenarios:
  - ../scenarios/heldout/cell_sizes/turku_125m_random.yaml
  - ../scenarios/heldout_utm/turku_random.yaml
  - ../scenarios/heldout/cell_sizes/turku_500m_random.yaml
  - ../scenarios/heldout/cell_sizes/bergen_125m_random.yaml
  - ../scenarios/heldout_utm/bergen_random.yaml
  - ../scenarios/heldout/cell_sizes/bergen_500m_random.yaml
  - ../scenarios/heldout/cell_sizes/chiloe_125m_random.yaml
  - ../scenarios/heldout_utm/chiloe_random.yaml
  - ../scenarios/heldout/cell_sizes/chiloe_500m_random.yaml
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
