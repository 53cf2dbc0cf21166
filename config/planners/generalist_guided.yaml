# The guided generalist: CNN-PPO over memory plus the believed chart's D* Lite route on
# the belief map (config/train/generalist_guided_long.yaml, stage 2 of
# tools/train_generalists.sh, regenerates it).
plugin: policy
model: ../../models/generalist_guided.safetensors
deterministic: true
shield: true   # never a move into what the radar shows as land (common/rl/README.md)
revisit_limit: 2   # at a cell visited more than twice, the route's move: no endless cycle
                   # (docs/generalisation.md, "Cycles"; chosen on the training charts, tools/tune_revisit_limit.sh)
route_tie_tolerance: 0   # the network chooses among the route's equally short moves only
                         # (docs/generalisation.md, "Choosing among the route's equals"; chosen
                         # on the training charts, tools/tune_policy_setting.sh)
route_tie_break: goal_bearing   # the route it is shown takes, among equally short moves, the one
                                # headed nearest the goal (as dstar_lite_bearing.yaml); chosen on the
                                # validation coasts (config/charts/validation/, docs/generalisation.md)
# Its route treats charted land that no scan has shown as a prior, not a wall: charts are
# often outdated. The prior is 32 per cell (as config/planners/dstar_lite_soft_chart.yaml),
# and each episode's scans show how often the chart's land is wrong, for its edge, the ring
# inside and its interior apart: the cost falls there (to 1 at the least) as the evidence
# comes in, the 32 weighing as 8 cells seen (dstar_lite_learned_chart.yaml; README
# "Generalisation", "Learning the chart's trust"; 8 chosen on the training charts). On a
# chart that proves right the cost stays 32, so known mode is generalist_guided_fixed_price.yaml's;
# on a chart known to be right, generalist_guided_trust_chart.yaml sails ~2 % shorter.
route_unseen_land_cost: 32
route_unseen_land_prior_cells: 8
# Per landmass too (route_unseen_land_landmass_prior_cells: 2) was measured and is not
# shipped (docs/generalisation.md, "D* Lite's stop, and learning each landmass's trust").
# Once a scan shows a class of charted land wrong, its price falls and D* Lite repairs much
# of the route: that repair runs after the move is decided, so the decision waits for none
# (planner node p99 in partial mode on the held-out Broughton chart 80-101 µs against 415-842,
# on kornati 137 against 443), and the route acts on what a scan showed of the chart's trust
# from the next scan on (README
# "Deciding before learning"; on the training charts partial-mode SPL 0.9608 -> 0.9603).
route_defer_repricing: true
