#include "usv/graph/chart_app.hpp"

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/rosout.hpp"

namespace usv::graph {

ChartApp::ChartApp(const ChartAppConfig& config) : config_(config), node_("chart", config.domain_id) {}

int ChartApp::run() {
  dds::RosoutLogger log(node_);
  const auto chart = chart_io::load_chart(config_.chart_yaml);
  auto writer = node_.make_writer<nav_msgs::msg::OccupancyGridPubSubType>(dds::topics::kChart,
                                                                        dds::profiles::kLatchedWriter);
  writer.write(dds::to_occupancy_grid(chart.grid, chart.metadata.origin_yaw));
  log.info("published chart " + chart.name + " (" + std::to_string(chart.grid.width()) + "x" +
           std::to_string(chart.grid.height()) + " cells, " + std::to_string(chart.grid.resolution()) +
           " m/cell, " + std::to_string(chart.grid.water_cell_count()) + " water cells) on /usv/chart");
  while (!node_.stopping()) node_.wait({}, std::chrono::milliseconds(1000));
  return 0;
}

}  // namespace usv::graph
