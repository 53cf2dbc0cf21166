# The guided generalist (generalist_guided.yaml) with a route that learns how far to trust
# the chart: charted land no scan has shown starts at 32 per cell, as there, and each
# episode's scans show how often the chart's land is wrong, for its edge, the ring inside
# and its interior apart; the cost falls where it proves wrong (dstar_lite_learned_chart.yaml,
# README "Generalisation", "Learning the chart's trust"). Shorter routes on outdated charts,
# a pair or two fewer reached on the mazes (the README's tables); on a right chart it is
# generalist_guided.yaml.
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
route_unseen_land_cost: 32
route_unseen_land_prior_cells: 8
