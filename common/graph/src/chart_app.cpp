#include "usv/graph/chart_app.hpp"

#include <stdexcept>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/graph/world_from_scenario.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::graph {

namespace {

std::string grid_summary(const std::string& name, const core::Grid& grid) {
  return name + " (" + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
         " cells, " + std::to_string(grid.resolution()) + " m/cell, " +
         std::to_string(grid.water_cell_count()) + " water cells)";
}

std::string counts_summary(const knowledge::CellCounts& c) {
  return "water " + std::to_string(c.water) + ", land " + std::to_string(c.land) +
         ", phantom land " + std::to_string(c.phantom_land) + ", uncharted land " +
         std::to_string(c.uncharted_land) + ", unknown " + std::to_string(c.unknown);
}

}  // namespace

ChartApp::ChartApp(const ChartAppConfig& config)
    : config_(config), node_("chart", config.domain_id) {
  if (config_.scenario_yaml.empty()) {
    if (config_.chart_yaml.empty())
      throw std::invalid_argument("chart node: give --chart FILE.yaml or --scenario FILE.yaml");
    const auto chart = chart_io::load_chart(config_.chart_yaml);
    message_ = dds::to_occupancy_grid(chart.grid, chart.metadata.origin_yaw);
    description_ = "chart " + grid_summary(chart.name, chart.grid);
    return;
  }
  const auto sc = scenario::load_scenario(config_.scenario_yaml);
  const auto w = world_from_scenario(sc, config_.chart_yaml);
  message_ = dds::to_occupancy_grid(*w.world.believed, w.origin_yaw);
  description_ = std::string(knowledge::to_string(w.mode)) + " chart of " + sc.file + ": " +
                 grid_summary(w.chart_name, *w.world.believed) + "; believed against true: " +
                 counts_summary(knowledge::count_cells(*w.world.truth, *w.world.believed));
}

int ChartApp::run() {
  dds::RosoutLogger log(node_);
  auto writer = node_.make_writer<nav_msgs::msg::OccupancyGridPubSubType>(dds::topics::kChart,
                                                                        dds::profiles::kLatchedWriter);
  writer.write(message_);
  log.info("published on /usv/chart: " + description_);
  while (!node_.stopping()) node_.wait(std::chrono::milliseconds(1000));
  return 0;
}

}  // namespace usv::graph
