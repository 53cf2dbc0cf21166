#pragma once
// The chart node: loads a map_server chart and publishes it latched on /usv/chart
// (reliable, transient local), so nodes that start later still receive it. Given a
// scenario, it publishes the BELIEVED chart of the scenario's knowledge block (known:
// the chart itself; partial: the perturbed chart; unknown: every cell -1), applied to
// the chart file or, without one, to the scenario's own chart. The simulator moves the
// USV on the truth, which it builds from the same scenario (world_from_scenario.hpp).
#include <optional>
#include <string>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "usv/dds/node.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/names/names.hpp"

namespace usv::graph {

struct ChartAppConfig {
  std::string chart_yaml;     // "": the scenario's chart (then scenario_yaml is required)
  std::string scenario_yaml;  // "": publish the chart as it is
  int domain_id = 0;
  // The node's namespace (default /usv: /usv/chart, ...) and remaps; see usv/names/names.hpp.
  names::NameResolver names;
};

class ChartApp {
 public:
  // Loads the chart (and scenario) and builds the grid to publish, then the node and its
  // writer; throws on a bad chart, scenario or knowledge block, naming the file and key.
  explicit ChartApp(const ChartAppConfig& config);
  int run();  // publishes, then serves late joiners until stop()
  void stop() { node_.stop(); }

 private:
  struct Chart {
    nav_msgs::msg::OccupancyGrid message;
    std::string description;  // what is published, for the log
    // chart_io::resolution_warning of the chart file, logged as a warning at the start.
    std::optional<std::string> resolution_warning;
  };
  static Chart load(const ChartAppConfig& config);

  Chart chart_;
  names::NameResolver names_;
  dds::DdsNode node_;
  dds::RosoutLogger log_;
  dds::Writer<nav_msgs::msg::OccupancyGridPubSubType> chart_writer_;
};

}  // namespace usv::graph
