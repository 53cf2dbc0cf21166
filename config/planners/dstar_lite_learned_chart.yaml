# D* Lite for a chart that may be outdated, learning how far: as dstar_lite_soft_chart.yaml
# (charted land no scan has shown is a prior at 32 per cell), but each episode's scans
# show how often the chart's land is wrong, for its edge, the ring inside and its interior
# apart, and the cost falls there (to 1 at the least) as the evidence comes in: a shifted
# coastline or a phantom island makes the edge cheap to try, the interior stays dear.
# 8: chosen on the training charts (README "Generalisation", "Learning the chart's trust").
plugin: dstar_lite
unseen_land_cost: 32
unseen_land_prior_cells: 8
# Charts are wrong by whole landmasses or along coasts, not cell by cell: each landmass
# (8-connected charted land) also learns its own price from what the scans show of it, the
# chart-wide one its prior weighing as 2 cells, so an island seen solid where the route
# probed it is dear to cross where it has not looked (README "D* Lite's stop, and learning
# each landmass's trust"; 2 chosen on the training charts, tools/tune_unseen_land_cost.sh).
unseen_land_landmass_prior_cells: 2
