#pragma once
// The radar simulator node. It owns time: for each step k of each episode it
// publishes /usv/state and /usv/radar for step k, waits for the /usv/cmd that
// answers step k, applies it through core::Episode, and publishes /usv/episode.
//
// The USV moves on the TRUE chart. With the scenario's knowledge mode known, that is the
// chart on /usv/chart. Otherwise /usv/chart carries only the planners' belief: the
// simulator builds the truth from its scenario (world_from_scenario.hpp), as the chart
// node built the belief, and checks that the chart it receives has the truth's size.
#include <chrono>
#include <memory>
#include <string>

#include "usv/dds/node.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::graph {

struct SimulatorAppConfig {
  scenario::Scenario scenario;
  int episodes = 0;     // 0: the scenario's
  long long seed = -1;  // -1: the scenario's
  int domain_id = 0;
  bool wait_for_logger = false;  // hold the first step until /usv/episode has a reader
  // Readers each of /usv/state, /usv/radar (and, waiting for a logger, /usv/episode)
  // must have before the first step: 2 when a recorder listens beside the planner
  // and logger, so it misses nothing of a volatile topic.
  int wait_for_readers = 1;
  std::chrono::milliseconds step_timeout{10000};  // a planner silent this long is an error
  bool print_stats = false;  // loop rate and per-step latency (state out -> command in)
};

class SimulatorApp {
 public:
  // Throws when the truth cannot be built (knowledge mode partial or unknown).
  explicit SimulatorApp(const SimulatorAppConfig& config);
  // 0 when every episode ran; 1 on a timeout or a bad chart.
  int run();
  void stop() { node_.stop(); }

 private:
  SimulatorAppConfig config_;
  std::shared_ptr<const core::Grid> truth_;  // null: the chart on /usv/chart is the truth
  dds::DdsNode node_;
};

}  // namespace usv::graph
