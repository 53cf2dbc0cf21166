#pragma once
// The planner node: answers each lockstep step with a move from any Planner built
// by the registry (A*, Dijkstra, greedy, a trained policy): swapping planners is a
// config change. Publishes the planner's global route on /usv/plan when it has one.
#include <memory>
#include <string>
#include <vector>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "usv/dds/node.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/planning/planner.hpp"
#include "usv/scenario/scenario.hpp"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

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
  // Creates the node, its readers (chart, state, radar) and writers (cmd, plan).
  PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner);
  int run();  // until stop()
  void stop() { node_.stop(); }

 private:
  void take_chart();
  void take_step();            // keeps the newest state and radar
  bool step_complete() const;  // a chart, and state and radar of the same step
  bool enough_cmd_readers();   // waits a while for them when there are too few
  void answer_step();
  void print_decision_stats();

  PlannerAppConfig config_;
  std::unique_ptr<planning::Planner> planner_;
  dds::DdsNode node_;
  dds::RosoutLogger log_;
  dds::Reader<nav_msgs::msg::OccupancyGridPubSubType> chart_reader_;
  dds::Reader<usv_msgs::msg::UsvStatePubSubType> state_reader_;
  dds::Reader<usv_msgs::msg::RadarScanPubSubType> radar_reader_;
  dds::Writer<usv_msgs::msg::MoveCommandPubSubType> cmd_writer_;
  dds::Writer<nav_msgs::msg::PathPubSubType> plan_writer_;

  std::shared_ptr<const core::Grid> grid_;
  // Reused from step to step, as every sample buffer here: no allocation per step.
  usv_msgs::msg::UsvState state_, incoming_state_;
  usv_msgs::msg::RadarScan radar_, incoming_radar_;
  core::Observation obs_;
  usv_msgs::msg::MoveCommand cmd_;
  bool have_state_ = false, have_radar_ = false;
  long long current_episode_ = -1;
  bool told_waiting_ = false;
  std::vector<double> decision_us_;
};

}  // namespace usv::graph
