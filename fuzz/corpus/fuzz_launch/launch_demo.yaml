# The demo graph: chart, radar simulator, planner and logger as four processes on
# the paper's Zhoushan chart, planning with the shipped guided generalist
# (models/generalist_guided.safetensors: CNN-PPO over a belief-map crop and the D* Lite
# route; config/planners/cnn_ppo.yaml runs the paper-style model). Swap the planner
# without rebuilding:
#   usv launch config/launch/demo.yaml planner:=$PWD/config/planners/astar.yaml
# The chart node publishes the scenario's chart, as the planners believe it (the
# scenario's knowledge: block); the simulator moves the USV on the true chart:
#   usv launch config/launch/demo.yaml scenario:=$PWD/config/scenarios/kornati_partial.yaml \
#     planner:=$PWD/config/planners/dstar_lite.yaml
# The chart node, planner and logger are respawned when they crash (the planner replays
# the pending episode, the logger resumes its files); the simulator owns the run, so
# its end ends the graph. Its step timeout leaves a respawned planner time to start
# (several seconds on a loaded machine) and to get the chart.
arguments:
  scenario:
    default: "$(share)/config/scenarios/zhoushan_random.yaml"
    description: scenario the graph runs (chart, knowledge, rules, start/goal choice)
  planner:
    default: "$(share)/config/planners/generalist_guided.yaml"
    description: planner config (plugin + parameters)
  episodes:
    default: "5"
    description: number of episodes
  seed:
    default: "1"
    description: seed of the start/goal sampling
  readers:
    default: "1"
    description: "readers each simulator topic and /usv/cmd need before the first step (2 with usv bag record running)"
  belief:
    default: "true"
    description: "the planner publishes its belief map (/usv/belief) and route (/usv/plan) after every step (false: only the route at each episode's start)"
nodes:
  - name: chart
    respawn: true
    respawn_delay: 0.5
    executable: usv_chart_node
    args: [--scenario, "$(arg scenario)"]
  - name: logger
    respawn: true
    respawn_delay: 0.5
    executable: usv_logger_node
    args: [--out, "$(out)", --scenario, "$(arg scenario)"]
  - name: planner
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)", --publish-belief, "$(arg belief)"]
  - name: simulator
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
