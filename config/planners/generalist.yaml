# The pure generalist: CNN-PPO over radar and memory only. Its memory starts all unknown
# (the model's chart_prior: false), so the chart the chart node publishes is never read;
# the route channel is D* Lite on what the radar has shown this episode
# (config/train/generalist_long.yaml, the last stage of tools/train_generalists.sh,
# regenerates it).
plugin: policy
model: ../../models/generalist.safetensors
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
