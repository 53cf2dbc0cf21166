#pragma once
// The logger node: the /rosout aggregator and the episode recorder. Writes, in its
// output folder:
//   log.txt        every /rosout line of every node, timestamped
//   episodes.csv   one row per finished episode (as it finishes)
//   episodes.json  the same episodes in `usv eval`'s JSON layout
//   paths.png      the chart with every episode's path
// and prints a table row per episode.
#include <string>

#include "usv/core/motion.hpp"
#include "usv/dds/node.hpp"

namespace usv::graph {

struct LoggerAppConfig {
  std::string out_dir = "runs/latest";
  int domain_id = 0;
  bool exit_after_last_episode = false;  // stop once the simulator reports its last one
  core::MotionRules rules;  // for the optimal lengths: the simulator's rules (--scenario)
};

class LoggerApp {
 public:
  explicit LoggerApp(const LoggerAppConfig& config);  // creates the folder, or throws
  int run();
  void stop() { node_.stop(); }

 private:
  LoggerAppConfig config_;
  dds::DdsNode node_;
};

}  // namespace usv::graph
