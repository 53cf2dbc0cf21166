#pragma once
// The true and the believed chart of a scenario, as the graph's nodes need them: the
// chart node publishes the believed chart on /usv/chart, the simulator moves the USV
// on the truth, and the logger measures optimal lengths and draws paths on the truth.
// All three build them here, from the same chart file and knowledge block, so they
// agree cell for cell (make_world is deterministic).
#include <filesystem>
#include <string>

#include "usv/knowledge/knowledge.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::graph {

struct ScenarioWorld {
  std::string chart_name;   // the chart file's stem, e.g. "kornati"
  double origin_yaw = 0.0;  // the chart's origin yaw, for publishing
  knowledge::KnowledgeMode mode = knowledge::KnowledgeMode::kKnown;
  knowledge::World world;
};

// Loads `chart_yaml` (empty: the scenario's own chart, which must then be the only one)
// and applies the scenario's knowledge block to it. Throws std::runtime_error naming the
// scenario file, and for a knowledge setting that does not fit the chart its key
// ("zz.yaml: knowledge.uncharted_islands: ..."); chart_io's errors name the chart file.
ScenarioWorld world_from_scenario(const scenario::Scenario& scenario,
                                  const std::filesystem::path& chart_yaml = {});

}  // namespace usv::graph
