#pragma once
// The planner node: answers each lockstep step with a move from any Planner built
// by the registry (A*, Dijkstra, greedy, a trained policy): swapping planners is a
// config change. Publishes the planner's global route on /usv/plan when it has one.
//
// With publish_belief, it publishes what it believes instead, as Nav2 users expect to see
// it: after each answered step, its belief map on /usv/belief (nav_msgs/OccupancyGrid with
// the chart's frame, resolution and origin) when the belief changed, and the route it means
// to follow from there on /usv/plan (nav_msgs/Path) when the route changed. Both carry the
// stamp of the /usv/state they answer, so a recording puts them on the episode's steps.
// A planner without a belief (A*, greedy) publishes none; one without a route (greedy), no
// plan.
//
// A planner that starts in the middle of an episode (respawned after a crash) gets the
// episode's earlier steps from the simulator's transient-local history and replays them
// through begin_episode and next_action before it answers the pending step, so a planner
// whose state lives within an episode (every built-in one, a deterministic policy)
// answers as the planner before it would have. Samples of an episode older than the
// newest one seen are ignored: a planner serves one simulator run.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "usv/dds/node.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/graph/still_waiting.hpp"
#include "usv/names/names.hpp"
#include "usv/planning/planner.hpp"
#include "usv/scenario/scenario.hpp"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace usv::graph {

struct PlannerAppConfig {
  core::EpisodeConfig episode;  // the rules the simulator plays by (corner cutting, radar)
  int domain_id = 0;
  // The node's namespace (default /usv: /usv/chart, ...) and remaps; see usv/names/names.hpp.
  names::NameResolver names;
  bool print_stats =
      false;  // decision latency (p50, p99) of next_action at exit, and of publishing
  // Answer no step before this many readers (the simulator, and a recorder that must
  // not miss the first commands) have matched /usv/cmd.
  int wait_for_readers = 1;
  // The belief map and the current route after every step (see above); off by default:
  // copying and comparing the belief costs the lockstep loop (README "Topics").
  bool publish_belief = false;
};

class PlannerApp {
 public:
  // Creates the node, its readers (chart, state, radar) and writers (cmd, plan).
  PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner);
  int run();  // until stop()
  void stop() { node_.stop(); }

 private:
  // The state and radar of one step of the newest episode, as received.
  struct StepSample {
    usv_msgs::msg::UsvState state;
    usv_msgs::msg::RadarScan radar;
    bool have_state = false, have_radar = false;
  };

  void take_chart();
  void take_step();  // files every state and radar under its step
  StepSample& slot(std::uint32_t episode, std::uint32_t step);  // null episode: older
  bool step_complete() const;  // a chart, and state and radar of an unanswered step
  bool enough_cmd_readers();   // waits a while for them when there are too few
  void begin_episode();        // at step 0, or replaying the steps before this one
  void answer_step();
  // The belief and route after `state`'s step, each when it changed since last published.
  void publish_belief(const usv_msgs::msg::UsvState& state);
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
  dds::Writer<nav_msgs::msg::OccupancyGridPubSubType> belief_writer_;  // with publish_belief only

  std::shared_ptr<const core::Grid> grid_;
  // Reused from step to step, as every sample buffer here: no allocation per step once
  // the longest episode has been seen.
  usv_msgs::msg::UsvState incoming_state_;
  usv_msgs::msg::RadarScan incoming_radar_;
  long long buffer_episode_ = -1;  // the episode steps_ holds
  std::vector<StepSample> steps_;  // by step number
  long long newest_step_ = -1;     // in steps_
  long long answered_step_ = -1;   // of current_episode_
  core::Observation obs_;
  usv_msgs::msg::MoveCommand cmd_;
  long long current_episode_ = -1;  // the episode begin_episode() was called for
  StepSample discard_;              // where samples of older episodes go
  std::optional<StillWaiting> waiting_for_readers_;  // set while too few /usv/cmd readers
  std::vector<double> decision_us_;
  std::vector<double> after_action_us_;
  std::vector<double> publish_us_;  // publish_belief() per step, with print_stats
  // The chart's message minus its cells: the belief goes out with its frame and geometry.
  nav_msgs::msg::OccupancyGrid belief_msg_;
  bool belief_published_ = false;
  std::vector<core::Cell> published_route_;
  bool route_published_ = false;
};

}  // namespace usv::graph
