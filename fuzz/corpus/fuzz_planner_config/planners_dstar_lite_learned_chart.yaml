# D* Lite for a chart that may be outdated, learning how far: as dstar_lite_soft_chart.yaml
# (charted land no scan has shown is a prior at 32 per cell), but each episode's scans
# show how often the chart's land is wrong, for its edge, the ring inside and its interior
# apart, and the cost falls there (to 1 at the least) as the evidence comes in: a shifted
# coastline or a phantom island makes the edge cheap to try, the interior stays dear.
# 8: chosen on the training charts (docs/generalisation.md, "Learning the chart's trust").
plugin: dstar_lite
unseen_land_cost: 32
unseen_land_prior_cells: 8
# Pricing each landmass apart too (unseen_land_landmass_prior_cells: 2) was measured and is
# not shipped: a wash on the training charts, mixed on the held-out sets, and worse where a
# shifted coast shuts channels inside a big landmass (README "D* Lite's stop, and learning
# each landmass's trust").
