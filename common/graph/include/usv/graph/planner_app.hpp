#pragma once
// The planner node: answers each lockstep step with a move from any Planner built
// by the registry (A*, Dijkstra, greedy, a trained policy): swapping planners is a
// config change. Publishes the planner's global route on /usv/plan when it has one.
#include <memory>
#include <string>

#include "usv/dds/node.hpp"
#include "usv/planning/planner.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::graph {

struct PlannerAppConfig {
  core::EpisodeConfig episode;  // the rules the simulator plays by (corner cutting, radar)
  int domain_id = 0;
  bool print_stats = false;  // decision latency (p50, p99) of next_action at exit
  // Answer no step before this many readers (the simulator, and a recorder that must
  // not miss the first commands) have matched /usv/cmd.
  int wait_for_readers = 1;
};

class PlannerApp {
 public:
  PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner);
  int run();  // until stop()
  void stop() { node_.stop(); }

 private:
  PlannerAppConfig config_;
  std::unique_ptr<planning::Planner> planner_;
  dds::DdsNode node_;
};

}  // namespace usv::graph
