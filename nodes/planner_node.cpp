// usv_planner_node: answers each step with a move from the configured planner.
#include "usv/cli/guarded_main.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/graph/planner_app.hpp"
#include "usv/names/names.hpp"
#include "usv/planning/registry.hpp"
#include "usv/rl/policy_planner.hpp"

int main(int argc, char** argv) {
  usv::dds::block_shutdown_signals();
  usv::rl::register_policy_planner();  // trained models plug in as `plugin: policy`
  return usv::cli::guarded_main("usv_planner_node", [&] {
    usv::cli::ArgParser args("usv_planner_node",
                             "Plans moves for the USV; the planner is chosen by configuration.");
    args.option("--planner-config", "FILE.yaml",
                "planner config: plugin: TYPE plus its parameters");
    args.option("--planner", "TYPE", "planner type, overriding the config's plugin");
    args.option("--scenario", "FILE.yaml",
                "the simulator's scenario, for its rules (corner cutting, radar)");
    args.option("--wait-for-readers", "N",
                "answer no step before N readers match /usv/cmd (2 with usv bag record running)",
                "1");
    args.option("--publish-belief", "true|false",
                "publish the planner's belief map on /usv/belief and its route after every step "
                "on /usv/plan (planners that have them)",
                "false");
    args.flag("--stats",
              "print the decision latency (p50, p99) of the planner at exit, and of the work it "
              "does once each move is out");
    args.option("--namespace", "NS",
                "ROS 2 namespace of the node's topics (default /usv; or --ros-args -r __ns:=NS)");
    args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
    // ROS 2's --ros-args -r __ns:=/usv1 -r FROM:=TO, as ros2 launch passes a namespace.
    const auto ros_args = usv::names::take_ros_args({argv + 1, argv + argc});
    args.parse(ros_args.rest);
    usv::graph::PlannerAppConfig config;
    if (auto s = args.get_optional("--scenario"))
      config.episode = usv::scenario::load_scenario(*s).episode;
    config.domain_id = usv::dds::resolve_domain_id(args.get_optional("--domain"));
    config.names = usv::names::make_resolver(args.get_optional("--namespace"), ros_args);
    config.print_stats = args.flag_set("--stats");
    config.publish_belief = args.get_bool("--publish-belief");
    config.wait_for_readers = args.get_int_in("--wait-for-readers", 1);
    auto planner = usv::planning::make_planner(args.get_optional("--planner-config"),
                                               args.get_optional("--planner"));
    usv::graph::PlannerApp app(config, std::move(planner));
    const auto stop_on_signal = usv::dds::on_shutdown([&app] { app.stop(); });
    return app.run();
  });
}
