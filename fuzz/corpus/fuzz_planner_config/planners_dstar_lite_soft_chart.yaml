# D* Lite for a chart that may be outdated: as dstar_lite.yaml, but charted land that no
# radar scan has shown yet is a prior, not a wall: the route may cross it at 32 cells of
# cost per cell, so it tries a channel the chart shows closed when the way round is long
# enough, and the radar shows what is there. 32: chosen on the training charts by
# tools/tune_unseen_land_cost.sh (README "Generalisation").
plugin: dstar_lite
unseen_land_cost: 32
