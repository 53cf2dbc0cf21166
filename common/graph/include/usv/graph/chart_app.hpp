#pragma once
// The chart node: loads a map_server chart and publishes it latched on /usv/chart
// (reliable, transient local), so nodes that start later still receive it.
#include <string>

#include "usv/dds/node.hpp"

namespace usv::graph {

struct ChartAppConfig {
  std::string chart_yaml;
  int domain_id = 0;
};

class ChartApp {
 public:
  explicit ChartApp(const ChartAppConfig& config);  // throws on a bad chart
  int run();  // publishes, then serves late joiners until stop()
  void stop() { node_.stop(); }

 private:
  ChartAppConfig config_;
  dds::DdsNode node_;
};

}  // namespace usv::graph
