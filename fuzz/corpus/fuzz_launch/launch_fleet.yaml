# A fleet: 8 vessels in one DDS domain, each a radar simulator and a planner in its own ROS 2
# namespace (/usv1 ... /usv8: /usv1/state, /usv1/cmd, /usv1/episode, ...), sharing one chart
# node (/usv/chart, remapped into every namespace: `chart:=/usv/chart`) and one logger, which
# reads every vessel's episode topic (--vessels) and writes the vessel of each episode
# (episodes.csv's first column, "vessel" in episodes.json). Vessel k runs its own seed
# (seedK, default k), so its episodes are those of a one-vessel run of that seed:
#   usv launch config/launch/fleet.yaml --out runs/fleet episodes:=3
#   usv launch config/launch/demo.yaml episodes:=3 seed:=5 planner:=$PWD/config/planners/astar.yaml
#     (the same episodes as /usv5 of the fleet)
# The simulators are not required: each ends after its episodes while the others go on;
# the logger ends the run once every vessel's last episode has ended
# (--exit-after-last-episode), and its end stops the graph. A* by default: 8 learned planners
# are 8 networks on a machine's cores. Every node talks over UDP (transports:=DEFAULT for
# shared memory too): with 18 participants on one host, Fast DDS 2.9's shared-memory transport
# left a late node without the chart in 4 of 10 runs, UDP in none of 10.
arguments:
  scenario:
    default: "$(share)/config/scenarios/zhoushan_random.yaml"
    description: scenario every vessel runs (chart, knowledge, rules, start/goal choice)
  planner:
    default: "$(share)/config/planners/astar.yaml"
    description: planner config of every vessel (plugin + parameters)
  episodes:
    default: "3"
    description: episodes per vessel
  transports:
    default: "UDPv4"
    description: "FASTDDS_BUILTIN_TRANSPORTS of every node: UDPv4, or DEFAULT (shared memory and UDP), with which a late node of the 18 missed the chart in 4 of 10 runs (README \"Several vessels in one domain\")"
  readers:
    default: "1"
    description: "readers each simulator topic and /usvK/cmd need before the first step (2 with usv bag record running)"
  seed1:
    default: "1"
    description: seed of vessel /usv1's start/goal sampling
  seed2:
    default: "2"
    description: seed of vessel /usv2's start/goal sampling
  seed3:
    default: "3"
    description: seed of vessel /usv3's start/goal sampling
  seed4:
    default: "4"
    description: seed of vessel /usv4's start/goal sampling
  seed5:
    default: "5"
    description: seed of vessel /usv5's start/goal sampling
  seed6:
    default: "6"
    description: seed of vessel /usv6's start/goal sampling
  seed7:
    default: "7"
    description: seed of vessel /usv7's start/goal sampling
  seed8:
    default: "8"
    description: seed of vessel /usv8's start/goal sampling
nodes:
  - name: chart
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_chart_node
    args: [--scenario, "$(arg scenario)"]
  - name: logger
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    executable: usv_logger_node
    args: [--out, "$(out)", --scenario, "$(arg scenario)", --vessels, "/usv1,/usv2,/usv3,/usv4,/usv5,/usv6,/usv7,/usv8", --exit-after-last-episode]
  - name: planner1
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv1
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator1
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv1
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed1)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner2
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv2
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator2
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv2
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed2)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner3
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv3
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator3
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv3
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed3)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner4
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv4
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator4
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv4
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed4)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner5
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv5
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator5
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv5
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed5)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner6
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv6
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator6
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv6
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed6)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner7
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv7
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator7
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv7
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed7)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
  - name: planner8
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv8
    remap: [{from: chart, to: /usv/chart}]
    respawn: true
    respawn_delay: 0.5
    executable: usv_planner_node
    args: [--planner-config, "$(arg planner)", --scenario, "$(arg scenario)", --wait-for-readers, "$(arg readers)"]
  - name: simulator8
    env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: "$(arg transports)"}]
    namespace: /usv8
    remap: [{from: chart, to: /usv/chart}]
    required: false
    executable: usv_radar_sim_node
    args: [--scenario, "$(arg scenario)", --episodes, "$(arg episodes)", --seed, "$(arg seed8)", --wait-for-logger, --wait-for-readers, "$(arg readers)", --step-timeout-ms, "30000"]
