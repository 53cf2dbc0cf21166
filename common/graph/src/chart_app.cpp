#include "usv/graph/chart_app.hpp"

#include <stdexcept>

#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/topic_names.hpp"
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
    : chart_(load(config)),
      names_(config.names),
      node_(config.names.logger_name("chart"), config.domain_id),
      log_(node_),
      chart_writer_(node_.make_writer<nav_msgs::msg::OccupancyGridPubSubType>(
          config.names.dds_topic(dds::relative_topics::kChart), dds::profiles::kLatchedWriter)) {}

ChartApp::Chart ChartApp::load(const ChartAppConfig& config) {
  Chart out;
  if (config.scenario_yaml.empty()) {
    if (config.chart_yaml.empty())
      throw std::invalid_argument("chart node: give --chart FILE.yaml or --scenario FILE.yaml");
    const auto chart = chart_io::load_chart(config.chart_yaml);
    out.message = dds::to_occupancy_grid(chart.grid, chart.metadata.origin_yaw);
    out.description = "chart " + grid_summary(chart.name, chart.grid);
    out.resolution_warning = chart_io::resolution_warning(
        config.chart_yaml, chart.grid.width(), chart.grid.height(), chart.grid.resolution());
    return out;
  }
  const auto sc = scenario::load_scenario(config.scenario_yaml);
  const auto w = world_from_scenario(sc, config.chart_yaml);
  const auto& truth = *w.world.truth;
  out.resolution_warning = chart_io::resolution_warning(
      config.chart_yaml.empty() ? sc.chart_path : std::filesystem::path(config.chart_yaml),
      truth.width(), truth.height(), truth.resolution());
  out.message = dds::to_occupancy_grid(*w.world.believed, w.origin_yaw);
  out.description = std::string(knowledge::to_string(w.mode)) + " chart of " + sc.file + ": " +
                    grid_summary(w.chart_name, *w.world.believed) + "; believed against true: " +
                    counts_summary(knowledge::count_cells(*w.world.truth, *w.world.believed));
  return out;
}

int ChartApp::run() {
  if (chart_.resolution_warning) log_.warn(*chart_.resolution_warning);
  chart_writer_.write(chart_.message);
  log_.info("published on " + names_.resolve(dds::relative_topics::kChart) + ": " +
            chart_.description);
  while (!node_.stopping()) node_.wait(std::chrono::milliseconds(1000));
  return 0;
}

}  // namespace usv::graph
