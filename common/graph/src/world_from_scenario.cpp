#include "usv/graph/world_from_scenario.hpp"

#include <memory>
#include <stdexcept>

#include "usv/chart_io/chart_loader.hpp"

namespace usv::graph {

ScenarioWorld world_from_scenario(const scenario::Scenario& scenario,
                                  const std::filesystem::path& chart_yaml) {
  const std::string where = scenario.file.empty() ? std::string("scenario") : scenario.file;
  if (chart_yaml.empty() && scenario.chart_paths.size() > 1) {
    throw std::runtime_error(
        where + ": lists " + std::to_string(scenario.chart_paths.size()) +
        " charts (for training); the graph runs one: give the chart node --chart FILE.yaml");
  }
  const auto chart = chart_io::load_chart(chart_yaml.empty() ? scenario.chart_path : chart_yaml);
  ScenarioWorld out;
  out.chart_name = chart.name;
  out.origin_yaw = chart.metadata.origin_yaw;
  out.mode = scenario.knowledge.mode;
  // No-go zones first: they are on the truth, and the believed chart starts from it.
  out.world =
      knowledge::make_world(std::make_shared<const core::Grid>(scenario::burn_no_go_zones(
                                chart.grid, scenario.no_go_zones, chart.metadata.yaml_path, where)),
                            scenario.knowledge, where, chart.metadata.yaml_path);
  return out;
}

}  // namespace usv::graph
