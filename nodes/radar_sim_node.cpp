// usv_radar_sim_node: runs a scenario's episodes in lockstep over DDS.
#include "usv/cli/guarded_main.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/graph/simulator_app.hpp"
#include "usv/names/names.hpp"

int main(int argc, char** argv) {
  usv::dds::block_shutdown_signals();
  return usv::cli::guarded_main("usv_radar_sim_node", [&] {
    usv::cli::ArgParser args(
        "usv_radar_sim_node",
        "Runs episodes in lockstep: state and radar for step k, then the command answering k.");
    args.option("--scenario", "FILE.yaml", "scenario (episode rules, rewards, start/goal)",
                std::nullopt, true);
    args.option("--episodes", "N", "episodes to run (default: the scenario's)");
    args.option("--seed", "S", "seed (default: the scenario's)");
    args.flag("--wait-for-logger", "hold the first step until /usv/episode has a reader");
    args.option("--step-timeout-ms", "MS", "fail if no command answers a step within this",
                "10000");
    args.option("--wait-for-readers", "N",
                "readers each lockstep topic (and /usv/episode with --wait-for-logger) needs "
                "before the first step",
                "1");
    args.flag("--stats", "print the loop rate and per-step latency at the end");
    args.option("--namespace", "NS",
                "ROS 2 namespace of the node's topics (default /usv; or --ros-args -r __ns:=NS)");
    args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
    // ROS 2's --ros-args -r __ns:=/usv1 -r FROM:=TO, as ros2 launch passes a namespace.
    const auto ros_args = usv::names::take_ros_args({argv + 1, argv + argc});
    args.parse(ros_args.rest);
    usv::graph::SimulatorAppConfig config;
    config.scenario = usv::scenario::load_scenario(args.get("--scenario"));
    if (args.has("--episodes")) config.episodes = args.get_int_in("--episodes", 1);
    if (args.has("--seed")) config.seed = args.get_int_at_least("--seed", 0);
    config.wait_for_logger = args.flag_set("--wait-for-logger");
    config.print_stats = args.flag_set("--stats");
    config.wait_for_readers = args.get_int_in("--wait-for-readers", 1);
    // At most a day: now + 9e18 ms overflows the steady clock, and the deadline is undefined.
    config.step_timeout =
        std::chrono::milliseconds(args.get_int_in("--step-timeout-ms", 1, 86'400'000));
    config.domain_id = usv::dds::resolve_domain_id(args.get_optional("--domain"));
    config.names = usv::names::make_resolver(args.get_optional("--namespace"), ros_args);
    usv::graph::SimulatorApp app(config);
    const auto stop_on_signal = usv::dds::on_shutdown([&app] { app.stop(); });
    return app.run();
  });
}
