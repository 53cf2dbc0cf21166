// usv_chart_node: publishes a map_server chart, latched, on /usv/chart.
#include "usv/cli/guarded_main.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/graph/chart_app.hpp"

int main(int argc, char** argv) {
  usv::dds::block_shutdown_signals();
  return usv::cli::guarded_main("usv_chart_node", [&] {
    usv::cli::ArgParser args("usv_chart_node", "Publishes a chart on /usv/chart (reliable, transient local).");
    args.option("--chart", "FILE.yaml", "map_server chart YAML", std::nullopt, true);
    args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
    args.parse(argc - 1, argv + 1);
    usv::graph::ChartAppConfig config{args.get("--chart"), usv::dds::resolve_domain_id(args.get_optional("--domain"))};
    usv::graph::ChartApp app(config);
    usv::dds::on_shutdown([&app] { app.stop(); });
    return app.run();
  });
}
