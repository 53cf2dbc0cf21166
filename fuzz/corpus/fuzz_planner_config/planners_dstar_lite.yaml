# The D* Lite planner (see README "Planners"): plans on the believed chart, writes each
# radar scan into its belief and repairs its route, for scenarios with a knowledge: block.
plugin: dstar_lite
