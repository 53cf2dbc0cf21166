// usv_chart_node: publishes a map_server chart, latched, on /usv/chart; with --scenario,
// the believed chart of the scenario's knowledge block.
#include "usv/cli/guarded_main.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/graph/chart_app.hpp"
#include "usv/names/names.hpp"

int main(int argc, char** argv) {
  usv::dds::block_shutdown_signals();
  return usv::cli::guarded_main("usv_chart_node", [&] {
    usv::cli::ArgParser args("usv_chart_node",
                             "Publishes a chart on /usv/chart (reliable, transient local).");
    args.option("--chart", "FILE.yaml",
                "map_server chart YAML (default with --scenario: the scenario's chart)");
    args.option("--scenario", "FILE.yaml",
                "publish the believed chart of this scenario's knowledge: block");
    args.option("--namespace", "NS",
                "ROS 2 namespace of the node's topics (default /usv; or --ros-args -r __ns:=NS)");
    args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
    // ROS 2's --ros-args -r __ns:=/usv1 -r FROM:=TO, as ros2 launch passes a namespace.
    const auto ros_args = usv::names::take_ros_args({argv + 1, argv + argc});
    args.parse(ros_args.rest);
    if (!args.has("--chart") && !args.has("--scenario"))
      args.fail("give --chart FILE.yaml, --scenario FILE.yaml or both");
    usv::graph::ChartAppConfig config;
    config.chart_yaml = args.get_optional("--chart").value_or("");
    config.scenario_yaml = args.get_optional("--scenario").value_or("");
    config.domain_id = usv::dds::resolve_domain_id(args.get_optional("--domain"));
    config.names = usv::names::make_resolver(args.get_optional("--namespace"), ros_args);
    usv::graph::ChartApp app(config);
    const auto stop_on_signal = usv::dds::on_shutdown([&app] { app.stop(); });
    return app.run();
  });
}
