// usv_logger_node: collects /rosout and records finished episodes to files.
#include <cstdlib>

#include "usv/cli/guarded_main.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/graph/logger_app.hpp"
#include "usv/names/names.hpp"
#include "usv/scenario/scenario.hpp"

int main(int argc, char** argv) {
  usv::dds::block_shutdown_signals();
  return usv::cli::guarded_main("usv_logger_node", [&] {
    usv::cli::ArgParser args(
        "usv_logger_node",
        "Aggregates /rosout and records episodes (log.txt, episodes.csv/json, paths.png).");
    args.option("--out", "DIR", "output folder", "runs/latest");
    args.option("--scenario", "FILE.yaml",
                "the simulator's scenario: the optimal lengths' rules, and the true chart when its "
                "knowledge mode is partial or unknown");
    args.flag("--exit-after-last-episode", "exit once the simulator reports its last episode");
    args.option(
        "--vessels", "NS[,NS...]",
        "log the episodes of these vessels' namespaces (/usv1,/usv2: their episode topics), "
        "each row naming its vessel (default: the logger's own namespace only)");
    args.flag("--resume",
              "continue the files of an earlier logger in --out (implied when usv launch respawns "
              "it: USV_RESPAWN_COUNT > 0)");
    args.option("--namespace", "NS",
                "ROS 2 namespace of the node's topics (default /usv; or --ros-args -r __ns:=NS)");
    args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
    // ROS 2's --ros-args -r __ns:=/usv1 -r FROM:=TO, as ros2 launch passes a namespace.
    const auto ros_args = usv::names::take_ros_args({argv + 1, argv + argc});
    args.parse(ros_args.rest);
    usv::graph::LoggerAppConfig config;
    config.out_dir = args.get("--out");
    config.exit_after_last_episode = args.flag_set("--exit-after-last-episode");
    const char* respawn_count = std::getenv("USV_RESPAWN_COUNT");
    config.resume = args.flag_set("--resume") || (respawn_count && std::atoi(respawn_count) > 0);
    if (auto s = args.get_optional("--scenario"))
      config.scenario = usv::scenario::load_scenario(*s);
    config.domain_id = usv::dds::resolve_domain_id(args.get_optional("--domain"));
    config.names = usv::names::make_resolver(args.get_optional("--namespace"), ros_args);
    if (auto v = args.get_optional("--vessels"))
      config.vessels = usv::graph::parse_vessel_list("--vessels", *v);
    usv::graph::LoggerApp app(config);
    const auto stop_on_signal = usv::dds::on_shutdown([&app] { app.stop(); });
    return app.run();
  });
}
