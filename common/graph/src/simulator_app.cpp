#include "usv/graph/simulator_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "usv/core/episode.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/graph/world_from_scenario.hpp"
#include "usv/scenario/episode_source.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace usv::graph {

using namespace std::chrono_literals;

namespace {

// Empty when `received` has the truth's geometry, else what differs.
std::string geometry_mismatch(const core::Grid& received, const core::Grid& truth) {
  // OccupancyGrid carries the resolution as a float32.
  const bool same_resolution =
      std::abs(received.resolution() - truth.resolution()) <= 1e-6 * truth.resolution();
  if (received.width() == truth.width() && received.height() == truth.height() && same_resolution)
    return {};
  return std::to_string(received.width()) + "x" + std::to_string(received.height()) + " cells of " +
         std::to_string(received.resolution()) + " m against the truth's " +
         std::to_string(truth.width()) + "x" + std::to_string(truth.height()) + " of " +
         std::to_string(truth.resolution()) + " m";
}

}  // namespace

SimulatorApp::SimulatorApp(const SimulatorAppConfig& config)
    : config_(config), node_("radar_simulator", config.domain_id) {
  if (config_.scenario.knowledge.mode != knowledge::KnowledgeMode::kKnown) {
    truth_ = world_from_scenario(config_.scenario).world.truth;
  }
}

int SimulatorApp::run() {
  dds::RosoutLogger log(node_);
  auto chart_reader = node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
      dds::topics::kChart, dds::profiles::kLatchedReader);
  auto state_writer = node_.make_writer<usv_msgs::msg::UsvStatePubSubType>(
      dds::topics::kState, dds::profiles::kLockstepWriter);
  auto radar_writer = node_.make_writer<usv_msgs::msg::RadarScanPubSubType>(
      dds::topics::kRadar, dds::profiles::kLockstepWriter);
  auto cmd_reader = node_.make_reader<usv_msgs::msg::MoveCommandPubSubType>(
      dds::topics::kCmd, dds::profiles::kLockstepReader);
  auto event_writer = node_.make_writer<usv_msgs::msg::EpisodeEventPubSubType>(
      dds::topics::kEpisode, dds::profiles::kEventsWriter);
  auto goal_writer = node_.make_writer<geometry_msgs::msg::PoseStampedPubSubType>(
      dds::topics::kGoal, dds::profiles::kLatchedWriter);

  // The chart comes from the chart node, latched.
  nav_msgs::msg::OccupancyGrid chart_msg;
  log.info("waiting for the chart on /usv/chart");
  while (!chart_reader.take(chart_msg)) {
    if (node_.stopping()) return 0;
    node_.wait({&chart_reader.data_condition()}, 500ms);
  }
  auto grid = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
  const auto& sc = config_.scenario;
  if (truth_) {
    const std::string mismatch = geometry_mismatch(*grid, *truth_);
    if (!mismatch.empty()) {
      log.error(sc.file + ": the chart on /usv/chart is not a belief of the scenario's chart " +
                sc.chart_path.string() + ": " + mismatch);
      return 1;
    }
    log.info(std::string("knowledge ") + knowledge::to_string(sc.knowledge.mode) +
             ": /usv/chart is the planners' belief; the USV moves on the true chart of " +
             sc.chart_path.string());
    grid = truth_;
  }
  const int episodes = config_.episodes > 0 ? config_.episodes : sc.episodes;
  const std::uint64_t seed = config_.seed >= 0 ? static_cast<std::uint64_t>(config_.seed) : sc.seed;
  std::unique_ptr<scenario::EpisodeSource> source;
  try {
    source = std::make_unique<scenario::EpisodeSource>(*grid, sc.episode, sc.start_goal, seed);
  } catch (const std::exception& e) {
    log.error(sc.file + ": " + e.what());
    return 1;
  }
  core::Episode env(grid, sc.episode);

  // Lockstep needs a planner on both sides of the loop before the first step.
  bool announced = false;
  const int readers = std::max(1, config_.wait_for_readers);
  while (cmd_reader.matched() == 0 || state_writer.matched() < readers || radar_writer.matched() < readers ||
         (config_.wait_for_logger && event_writer.matched() < readers)) {
    if (node_.stopping()) return 0;
    if (!announced) {
      log.info(config_.wait_for_logger ? "waiting for a planner on /usv/cmd and a logger on /usv/episode"
                                       : "waiting for a planner on /usv/cmd");
      announced = true;
    }
    std::this_thread::sleep_for(20ms);
  }
  log.info("running " + std::to_string(episodes) + " episodes, seed " + std::to_string(seed));

  usv_msgs::msg::MoveCommand cmd;
  std::vector<double> latency_us;
  const auto loop_start = std::chrono::steady_clock::now();
  for (int ep = 0; ep < episodes; ++ep) {
    const auto pair = source->episode(ep);
    env.reset(pair.start, pair.goal);
    goal_writer.write(dds::cell_pose_stamped(*grid, pair.goal));
    while (!env.done()) {
      const auto& obs = env.observation();
      const auto step = static_cast<std::uint32_t>(obs.step);
      const auto sent = std::chrono::steady_clock::now();
      state_writer.write(dds::to_state(*grid, obs, static_cast<std::uint32_t>(ep)));
      radar_writer.write(dds::to_radar(*grid, obs, sc.episode.radar.range_m, static_cast<std::uint32_t>(ep)));
      // Wait for the command that answers this step; older ones are stale.
      const auto deadline = std::chrono::steady_clock::now() + config_.step_timeout;
      bool answered = false;
      while (!answered) {
        while (cmd_reader.take(cmd)) {
          if (cmd.episode() == static_cast<std::uint32_t>(ep) && cmd.step() == step) {
            answered = true;
            break;
          }
        }
        if (answered) break;
        if (node_.stopping()) return 0;
        if (std::chrono::steady_clock::now() > deadline) {
          log.error("no command for episode " + std::to_string(ep) + " step " + std::to_string(step) +
                    " within " + std::to_string(config_.step_timeout.count()) + " ms: is the planner alive?");
          return 1;
        }
        node_.wait({&cmd_reader.data_condition()}, 100ms);
      }
      if (config_.print_stats) {
        latency_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent).count());
      }
      core::Action action;
      try {
        action = core::action_from_int(cmd.action());
      } catch (const std::out_of_range& e) {
        log.error(std::string("planner sent a bad command: ") + e.what());
        return 1;
      }
      const auto result = env.step(action);
      usv_msgs::msg::EpisodeEvent ev;
      ev.header().stamp(dds::now_msg());
      ev.header().frame_id("map");
      ev.episode(static_cast<std::uint32_t>(ep));
      ev.step(step);
      ev.action(cmd.action());
      ev.plan_status(cmd.plan_status());
      ev.plan_message(cmd.plan_message());
      ev.cell_x(result.cell.x);
      ev.cell_y(result.cell.y);
      ev.reward(result.reward);
      ev.episode_return(env.episode_return());
      ev.outcome(static_cast<std::uint8_t>(result.outcome));
      ev.start_x(pair.start.x);
      ev.start_y(pair.start.y);
      ev.goal_x(pair.goal.x);
      ev.goal_y(pair.goal.y);
      ev.path_length_m(env.path_length_m());
      ev.last_episode(result.done() && ep == episodes - 1);
      event_writer.write(ev);
    }
    log.info("episode " + std::to_string(ep) + ": " + core::outcome_name(env.outcome()) + " after " +
             std::to_string(env.steps()) + " steps");
  }
  if (config_.print_stats && !latency_us.empty()) {
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
    const std::size_t n = latency_us.size();
    std::sort(latency_us.begin(), latency_us.end());
    std::printf("loop_stats steps=%zu seconds=%.3f steps_per_s=%.1f p50_us=%.1f p99_us=%.1f\n", n, secs, n / secs,
                latency_us[n / 2], latency_us[std::min(n - 1, n * 99 / 100)]);
    std::fflush(stdout);
  }
  // The logger must have every event before the graph is stopped.
  if (!event_writer.wait_for_acknowledgments(5000ms)) log.warn("not every episode event was acknowledged");
  log.info("all episodes done");
  return 0;
}

}  // namespace usv::graph
