image: a.png
resolution: 250
origin: [0, 0, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
seed: 3
archipelago:
  width: 60
  height: 50
  feature_cells: 8
