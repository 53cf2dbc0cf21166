#pragma once
// The radar simulator node. It owns time: for each step k of each episode it
// publishes /usv/state and /usv/radar for step k, waits for the /usv/cmd that
// answers step k, applies it through core::Episode, and publishes /usv/episode.
//
// The USV moves on the TRUE chart. With the scenario's knowledge mode known, that is the
// chart on /usv/chart. On a chart with a geo block it also publishes the USV's position as
// sensor_msgs/NavSatFix on /usv/fix with each state. Otherwise /usv/chart carries only the
// planners' belief: the simulator builds the truth from its scenario (world_from_scenario.hpp), as
// the chart node built the belief, and checks that the chart it receives has the truth's size.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "sensor_msgs/msg/NavSatFixPubSubTypes.h"
#include "usv/core/episode.hpp"
#include "usv/dds/node.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/names/names.hpp"
#include "usv/scenario/episode_source.hpp"
#include "usv/scenario/scenario.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace usv::graph {

struct SimulatorAppConfig {
  scenario::Scenario scenario;
  int episodes = 0;     // 0: the scenario's
  long long seed = -1;  // -1: the scenario's
  int domain_id = 0;
  // The node's namespace (default /usv: /usv/chart, ...) and remaps; see usv/names/names.hpp.
  names::NameResolver names;
  bool wait_for_logger = false;  // hold the first step until /usv/episode has a reader
  // Readers each of /usv/state, /usv/radar (and, waiting for a logger, /usv/episode)
  // must have before the first step: 2 when a recorder listens beside the planner
  // and logger, so it misses nothing of a volatile topic.
  int wait_for_readers = 1;
  // A planner silent this long is an error; counted again from when a planner joins.
  std::chrono::milliseconds step_timeout{10000};
  bool print_stats = false;  // loop rate and per-step latency (state out -> command in)
};

class SimulatorApp {
 public:
  // Builds the truth (knowledge mode partial or unknown; throws when it cannot), then the
  // node, its readers (chart, cmd) and writers (state, radar, episode, goal).
  explicit SimulatorApp(const SimulatorAppConfig& config);
  // 0 when every episode ran (or on stop()); 1 on a timeout, a bad chart or a bad command.
  int run();
  void stop() { node_.stop(); }

 private:
  // What a step of run() says about the rest of the run.
  enum class Next { kGoOn, kStop, kFail };

  Next receive_chart();    // the chart, checked against the truth: the grid the USV moves on
  Next choose_episodes();  // how many, the seed and their start/goal pairs
  Next wait_for_planner_and_logger();
  Next run_episode(int episode);
  void publish_step(int episode, const core::Observation& obs);
  Next await_command(int episode, std::uint32_t step);  // into cmd_
  void publish_event(int episode, std::uint32_t step, const core::StartGoal& pair,
                     const core::StepResult& result);
  void print_loop_stats(std::chrono::steady_clock::time_point loop_start);
  // Every event acknowledged by every matched reader (and, waiting for a logger, by one).
  bool events_acknowledged(std::chrono::milliseconds timeout);

  SimulatorAppConfig config_;
  std::shared_ptr<const core::Grid> truth_;  // null: the chart on /usv/chart is the truth
  dds::DdsNode node_;
  dds::RosoutLogger log_;
  dds::Reader<nav_msgs::msg::OccupancyGridPubSubType> chart_reader_;
  dds::Writer<usv_msgs::msg::UsvStatePubSubType> state_writer_;
  dds::Writer<usv_msgs::msg::RadarScanPubSubType> radar_writer_;
  dds::Reader<usv_msgs::msg::MoveCommandPubSubType> cmd_reader_;
  dds::Writer<usv_msgs::msg::EpisodeEventPubSubType> event_writer_;
  dds::Writer<geometry_msgs::msg::PoseStampedPubSubType> goal_writer_;
  // /usv/fix: the USV's cell centre in lat/lon, published beside /usv/state when the scenario's
  // chart has a geo block (geo_), so map views (Foxglove's Map panel) can show it.
  dds::Writer<sensor_msgs::msg::NavSatFixPubSubType> fix_writer_;

  // The run, as receive_chart() and choose_episodes() set it up.
  std::shared_ptr<const core::Grid> grid_;
  int episodes_ = 0;
  std::uint64_t seed_ = 0;
  std::unique_ptr<scenario::EpisodeSource> source_;
  std::optional<geo::GeoReference> geo_;
  std::optional<core::Episode> env_;
  usv_msgs::msg::MoveCommand cmd_;  // the command answering the current step
  std::vector<double> latency_us_;  // per step, with print_stats
};

}  // namespace usv::graph
