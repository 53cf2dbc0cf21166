#pragma once
// The logger node: the /rosout aggregator and the episode recorder. Writes, in its
// output folder:
//   log.txt        every /rosout line of every node, timestamped
//   episodes.csv   one row per finished episode (as it finishes)
//   episodes.json  the same episodes in `usv eval`'s JSON layout
//   paths.png      the chart with every episode's path
// and prints a table row per episode. Optimal lengths and paths.png are of the TRUE
// chart: the one on /usv/chart, unless the scenario's knowledge mode is partial or
// unknown, when /usv/chart is only the planners' belief and the logger builds the truth
// from the scenario (world_from_scenario.hpp), as the simulator does.
#include <memory>
#include <optional>
#include <string>

#include "usv/core/grid.hpp"
#include "usv/dds/node.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::graph {

struct LoggerAppConfig {
  std::string out_dir = "runs/latest";
  int domain_id = 0;
  bool exit_after_last_episode = false;  // stop once the simulator reports its last one
  // The simulator's scenario (--scenario): its rules for the optimal lengths, its
  // knowledge block for the truth. None: default rules, the chart on /usv/chart.
  std::optional<scenario::Scenario> scenario;
};

class LoggerApp {
 public:
  // Creates the folder and builds the truth (knowledge mode partial, unknown), or throws.
  explicit LoggerApp(const LoggerAppConfig& config);
  int run();
  void stop() { node_.stop(); }

 private:
  LoggerAppConfig config_;
  core::MotionRules rules_;
  knowledge::KnowledgeMode mode_ = knowledge::KnowledgeMode::kKnown;
  std::shared_ptr<const core::Grid> truth_;  // null: the chart on /usv/chart is the truth
  dds::DdsNode node_;
};

}  // namespace usv::graph
