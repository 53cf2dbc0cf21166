#include "usv/graph/simulator_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "usv/core/percentile.hpp"
#include "usv/core/radar.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/graph/nav_sat_fix.hpp"
#include "usv/graph/still_waiting.hpp"
#include "usv/graph/world_from_scenario.hpp"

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

std::shared_ptr<const core::Grid> truth_of(const scenario::Scenario& scenario) {
  if (scenario.knowledge.mode == knowledge::KnowledgeMode::kKnown) return nullptr;
  return world_from_scenario(scenario).world.truth;
}

}  // namespace

SimulatorApp::SimulatorApp(const SimulatorAppConfig& config)
    : config_(config),
      truth_(truth_of(config_.scenario)),
      node_(config.names.logger_name("radar_simulator"), config.domain_id),
      log_(node_),
      chart_reader_(node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
          config.names.dds_topic(dds::relative_topics::kChart), dds::profiles::kLatchedReader)),
      state_writer_(node_.make_writer<usv_msgs::msg::UsvStatePubSubType>(
          config.names.dds_topic(dds::relative_topics::kState), dds::profiles::kLockstepWriter)),
      radar_writer_(node_.make_writer<usv_msgs::msg::RadarScanPubSubType>(
          config.names.dds_topic(dds::relative_topics::kRadar), dds::profiles::kLockstepWriter)),
      cmd_reader_(node_.make_reader<usv_msgs::msg::MoveCommandPubSubType>(
          config.names.dds_topic(dds::relative_topics::kCmd), dds::profiles::kLockstepReader)),
      event_writer_(node_.make_writer<usv_msgs::msg::EpisodeEventPubSubType>(
          config.names.dds_topic(dds::relative_topics::kEpisode), dds::profiles::kEventsWriter)),
      goal_writer_(node_.make_writer<geometry_msgs::msg::PoseStampedPubSubType>(
          config.names.dds_topic(dds::relative_topics::kGoal), dds::profiles::kLatchedWriter)),
      fix_writer_(node_.make_writer<sensor_msgs::msg::NavSatFixPubSubType>(
          config.names.dds_topic(dds::relative_topics::kFix), dds::profiles::kLockstepWriter)) {}

int SimulatorApp::run() {
  Next next = receive_chart();
  if (next == Next::kGoOn) next = choose_episodes();
  if (next == Next::kGoOn) next = wait_for_planner_and_logger();
  const auto loop_start = std::chrono::steady_clock::now();
  for (int ep = 0; ep < episodes_ && next == Next::kGoOn; ++ep) next = run_episode(ep);
  if (next != Next::kGoOn) return next == Next::kFail ? 1 : 0;
  print_loop_stats(loop_start);
  // The logger (and a recorder) must have every event before the graph is stopped: a reader
  // still matched that has not acknowledged them all is a run with a hole. A logger killed
  // near the end stays matched until its participant's lease (10 s) runs out, and only then
  // can its respawned successor's acknowledgments complete the set.
  // With --wait-for-logger every episode's events were acknowledged before the next began,
  // so what is left unacknowledged here is a dead logger's, which its respawned successor
  // takes from the history: a warning. Without it, a hole: the run fails.
  if (!events_acknowledged(config_.wait_for_logger ? 20000ms : 5000ms)) {
    const std::string what = "not every episode event was acknowledged by the " +
                             std::to_string(event_writer_.matched()) + " reader(s) of " +
                             config_.names.resolve(dds::relative_topics::kEpisode);
    if (config_.wait_for_logger) {
      log_.warn(what);
    } else {
      log_.error(what);
      return 1;
    }
  }
  log_.info("all episodes done");
  return 0;
}

bool SimulatorApp::events_acknowledged(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline && !node_.stopping()) {
    const bool logger_there = !config_.wait_for_logger || event_writer_.matched() > 0;
    if (logger_there && event_writer_.wait_for_acknowledgments(500ms)) return true;
    if (!logger_there) node_.wait(100ms);
  }
  return false;
}

SimulatorApp::Next SimulatorApp::receive_chart() {
  // The chart comes from the chart node, latched.
  nav_msgs::msg::OccupancyGrid chart_msg;
  const std::string chart_topic = config_.names.resolve(dds::relative_topics::kChart);
  log_.info("waiting for the chart on " + chart_topic);
  // A chart writer matched but no chart is a durability mismatch; none matched, a chart node
  // missing from the domain or (secured) a pair that never authenticated.
  const auto chart_status = [&] {
    return std::to_string(chart_reader_.matched()) + " chart writers matched on " + chart_topic +
           "; " + node_.peer_report();
  };
  StillWaiting still_waiting;
  while (!chart_reader_.take(chart_msg)) {
    if (node_.stopping()) {
      log_.warn("stopped while waiting for the chart: " + chart_status());
      return Next::kStop;
    }
    if (const auto waited = still_waiting.due()) {
      log_.warn("still waiting for the chart after " + std::to_string(*waited) +
                " s: " + chart_status());
    }
    node_.wait(500ms);
  }
  node_.stop_waking_on(chart_reader_);  // read once; a later sample is not taken
  grid_ = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
  const std::string blind =
      scenario::check_radar_on_chart(config_.scenario, grid_->resolution(), "on /usv/chart");
  if (!blind.empty()) log_.warn(config_.scenario.file + ": " + blind);
  if (!truth_) return Next::kGoOn;
  const auto& sc = config_.scenario;
  const std::string mismatch = geometry_mismatch(*grid_, *truth_);
  if (!mismatch.empty()) {
    log_.error(sc.file + ": the chart on " + config_.names.resolve(dds::relative_topics::kChart) +
               " is not a belief of the scenario's chart " + sc.chart_path.string() + ": " +
               mismatch);
    return Next::kFail;
  }
  log_.info(std::string("knowledge ") + knowledge::to_string(sc.knowledge.mode) + ": " +
            config_.names.resolve(dds::relative_topics::kChart) +
            " is the planners' belief; the USV moves on the true chart of " +
            sc.chart_path.string());
  grid_ = truth_;
  return Next::kGoOn;
}

SimulatorApp::Next SimulatorApp::choose_episodes() {
  const auto& sc = config_.scenario;
  episodes_ = config_.episodes > 0 ? config_.episodes : sc.episodes;
  seed_ = config_.seed >= 0 ? static_cast<std::uint64_t>(config_.seed) : sc.seed;
  try {
    source_ = std::make_unique<scenario::EpisodeSource>(*grid_, sc.episode, sc.start_goal, seed_);
  } catch (const std::exception& e) {
    log_.error(sc.file + ": " + e.what());
    return Next::kFail;
  }
  env_.emplace(grid_, sc.episode);
  try {
    if (auto bounds = chart_io::load_geo_bounds(sc.chart_path, grid_->width(), grid_->height()))
      geo_.emplace(*bounds, grid_->resolution(), sc.chart_path.string());
  } catch (const std::exception& e) {
    log_.error(std::string("the geo block of the chart: ") + e.what());
    return Next::kFail;
  }
  return Next::kGoOn;
}

SimulatorApp::Next SimulatorApp::wait_for_planner_and_logger() {
  // Lockstep needs a planner on both sides of the loop before the first step.
  const int readers = std::max(1, config_.wait_for_readers);
  const auto ready = [&] {
    return cmd_reader_.matched() > 0 && state_writer_.matched() >= readers &&
           radar_writer_.matched() >= readers &&
           (!config_.wait_for_logger || event_writer_.matched() >= readers);
  };
  // Which of the matches is missing: what a user (or a test's log) needs when a graph stalls.
  const auto status = [&] {
    const auto of = [&](int matched, const char* topic) {
      return config_.names.resolve(topic) + " " + std::to_string(matched) + " of " +
             std::to_string(readers);
    };
    std::string s = "planners on " + config_.names.resolve(dds::relative_topics::kCmd) + " " +
                    std::to_string(cmd_reader_.matched()) + " of 1; readers on " +
                    of(state_writer_.matched(), dds::relative_topics::kState) + ", " +
                    of(radar_writer_.matched(), dds::relative_topics::kRadar);
    if (config_.wait_for_logger)
      s += ", " + of(event_writer_.matched(), dds::relative_topics::kEpisode);
    return s + "; " + node_.peer_report();
  };
  if (!ready()) {
    if (node_.stopping()) return Next::kStop;
    log_.info(
        config_.wait_for_logger
            ? "waiting for a planner on " + config_.names.resolve(dds::relative_topics::kCmd) +
                  " and a logger on " + config_.names.resolve(dds::relative_topics::kEpisode)
            : "waiting for a planner on " + config_.names.resolve(dds::relative_topics::kCmd));
    StillWaiting still_waiting;
    while (!node_.wait_for_matches(ready, 1000ms)) {
      if (node_.stopping()) {
        log_.warn("stopped before the first step: " + status());
        return Next::kStop;
      }
      if (const auto waited = still_waiting.due())
        log_.warn("still waiting after " + std::to_string(*waited) + " s: " + status());
    }
  }
  log_.info("running " + std::to_string(episodes_) + " episodes, seed " + std::to_string(seed_));
  return Next::kGoOn;
}

SimulatorApp::Next SimulatorApp::run_episode(int ep) {
  const auto pair = source_->episode(ep);
  env_->reset(pair.start, pair.goal);
  goal_writer_.write(dds::cell_pose_stamped(*grid_, pair.goal));
  while (!env_->done()) {
    const auto step = static_cast<std::uint32_t>(env_->observation().step);
    const auto sent = std::chrono::steady_clock::now();
    publish_step(ep, env_->observation());
    if (const Next next = await_command(ep, step); next != Next::kGoOn) return next;
    if (config_.print_stats) {
      latency_us_.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent)
              .count());
    }
    core::Action action;
    try {
      action = core::action_from_int(cmd_.action());
    } catch (const std::out_of_range& e) {
      log_.error(std::string("planner sent a bad command: ") + e.what());
      return Next::kFail;
    }
    publish_event(ep, step, pair, env_->step(action));
  }
  // The event history covers a few episodes only: a logger that died (it stays matched
  // until its lease runs out) holds the run here, not behind an overwritten history.
  if (config_.wait_for_logger && !events_acknowledged(config_.step_timeout)) {
    log_.error("the events of episode " + std::to_string(ep) + " were not acknowledged within " +
               std::to_string(config_.step_timeout.count()) + " ms: is the logger alive?");
    return Next::kFail;
  }
  log_.info("episode " + std::to_string(ep) + ": " + core::outcome_name(env_->outcome()) +
            " after " + std::to_string(env_->steps()) + " steps");
  return Next::kGoOn;
}

void SimulatorApp::publish_step(int ep, const core::Observation& obs) {
  const auto episode = static_cast<std::uint32_t>(ep);
  state_writer_.write(dds::to_state(*grid_, obs, episode));
  if (geo_) {
    sensor_msgs::msg::NavSatFix fix = nav_sat_fix(*geo_, obs.position, grid_->resolution());
    fix.header().stamp(dds::now_msg());
    fix.header().frame_id("map");
    fix_writer_.write(fix);
  }
  radar_writer_.write(dds::to_radar(*grid_, obs, config_.scenario.episode.radar.range_m, episode));
}

SimulatorApp::Next SimulatorApp::await_command(int ep, std::uint32_t step) {
  // Older commands are stale: only the one answering this step counts.
  auto deadline = std::chrono::steady_clock::now() + config_.step_timeout;
  int planners_seen = cmd_reader_.matched_total();
  while (true) {
    // A planner that joins meanwhile (respawned after a crash; the dead one stays matched
    // until its lease runs out) gets the whole timeout to take the pending step.
    if (const int seen = cmd_reader_.matched_total(); seen != planners_seen) {
      planners_seen = seen;
      deadline = std::chrono::steady_clock::now() + config_.step_timeout;
      log_.info("a planner joined " + config_.names.resolve(dds::relative_topics::kCmd) +
                " at episode " + std::to_string(ep) + " step " + std::to_string(step));
    }
    while (cmd_reader_.take(cmd_)) {
      if (cmd_.episode() == static_cast<std::uint32_t>(ep) && cmd_.step() == step)
        return Next::kGoOn;
    }
    if (node_.stopping()) return Next::kStop;
    if (std::chrono::steady_clock::now() > deadline) {
      log_.error("no command for episode " + std::to_string(ep) + " step " + std::to_string(step) +
                 " within " + std::to_string(config_.step_timeout.count()) +
                 " ms: is the planner alive?");
      return Next::kFail;
    }
    node_.wait(100ms);
  }
}

void SimulatorApp::publish_event(int ep, std::uint32_t step, const core::StartGoal& pair,
                                 const core::StepResult& result) {
  usv_msgs::msg::EpisodeEvent ev;
  ev.header().stamp(dds::now_msg());
  ev.header().frame_id("map");
  ev.episode(static_cast<std::uint32_t>(ep));
  ev.step(step);
  ev.action(cmd_.action());
  ev.plan_status(cmd_.plan_status());
  ev.plan_message(cmd_.plan_message());
  ev.cell_x(result.cell.x);
  ev.cell_y(result.cell.y);
  ev.reward(result.reward);
  ev.episode_return(env_->episode_return());
  ev.outcome(static_cast<std::uint8_t>(result.outcome));
  ev.start_x(pair.start.x);
  ev.start_y(pair.start.y);
  ev.goal_x(pair.goal.x);
  ev.goal_y(pair.goal.y);
  ev.path_length_m(env_->path_length_m());
  ev.last_episode(result.done() && ep == episodes_ - 1);
  event_writer_.write(ev);
}

void SimulatorApp::print_loop_stats(std::chrono::steady_clock::time_point loop_start) {
  if (!config_.print_stats || latency_us_.empty()) return;
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  const std::size_t n = latency_us_.size();
  const double p50 = core::percentile(latency_us_, 0.5), p99 = core::percentile(latency_us_, 0.99);
  std::printf("loop_stats steps=%zu seconds=%.3f steps_per_s=%.1f p50_us=%.1f p99_us=%.1f\n", n,
              secs, n / secs, p50, p99);
  std::fflush(stdout);
}

}  // namespace usv::graph
