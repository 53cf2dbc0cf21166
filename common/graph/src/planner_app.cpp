#include "usv/graph/planner_app.hpp"

#include <algorithm>
#include <cstdio>

#include "usv/core/percentile.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"
#include "usv/dds/topic_names.hpp"

namespace usv::graph {

static_assert(static_cast<int>(planning::PlanCode::kNoPath) ==
                  usv_msgs::msg::MoveCommand_Constants::PLAN_NO_PATH,
              "planning::PlanCode and the PLAN_* values of MoveCommand.idl must agree");

using namespace std::chrono_literals;

namespace {
bool same_chart(const core::Grid& a, const core::Grid& b) {
  return a.width() == b.width() && a.height() == b.height() && a.resolution() == b.resolution() &&
         a.origin_x() == b.origin_x() && a.origin_y() == b.origin_y() &&
         a.occupancy() == b.occupancy();
}
}  // namespace

PlannerApp::PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner)
    : config_(config),
      planner_(std::move(planner)),
      node_(config.names.logger_name("planner"), config.domain_id),
      log_(node_),
      chart_reader_(node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
          config.names.dds_topic(dds::relative_topics::kChart), dds::profiles::kLatchedReader)),
      state_reader_(node_.make_reader<usv_msgs::msg::UsvStatePubSubType>(
          config.names.dds_topic(dds::relative_topics::kState), dds::profiles::kLockstepReader)),
      radar_reader_(node_.make_reader<usv_msgs::msg::RadarScanPubSubType>(
          config.names.dds_topic(dds::relative_topics::kRadar), dds::profiles::kLockstepReader)),
      cmd_writer_(node_.make_writer<usv_msgs::msg::MoveCommandPubSubType>(
          config.names.dds_topic(dds::relative_topics::kCmd), dds::profiles::kLockstepWriter)),
      plan_writer_(node_.make_writer<nav_msgs::msg::PathPubSubType>(
          config.names.dds_topic(dds::relative_topics::kPlan),
          config.publish_belief ? dds::profiles::kViewWriter : dds::profiles::kLatchedWriter)) {
  // Latched as the chart is (Nav2's costmap and map topics are too): RViz or Foxglove
  // started mid-episode draws the current belief at once; a history of 100 so that a
  // recorder a few steps behind still gets every map (config/qos/usv_qos.xml).
  if (config_.publish_belief) {
    belief_writer_ = node_.make_writer<nav_msgs::msg::OccupancyGridPubSubType>(
        config.names.dds_topic(dds::relative_topics::kBelief), dds::profiles::kViewWriter);
  }
}

int PlannerApp::run() {
  log_.info("planner " + planner_->type() + " ready, waiting for the chart on " +
            config_.names.resolve(dds::relative_topics::kChart));
  StillWaiting chart_wait;
  while (!node_.stopping()) {
    take_chart();
    if (!grid_) {
      if (const auto waited = chart_wait.due()) {
        log_.warn("still waiting for the chart after " + std::to_string(*waited) +
                  " s: " + std::to_string(chart_reader_.matched()) + " chart writers matched on " +
                  config_.names.resolve(dds::relative_topics::kChart) + "; " + node_.peer_report());
      }
    }
    take_step();
    if (!step_complete()) {
      node_.wait(500ms);
      continue;
    }
    if (!enough_cmd_readers()) continue;  // the step stays pending
    answer_step();
  }
  print_decision_stats();
  return 0;
}

void PlannerApp::take_chart() {
  nav_msgs::msg::OccupancyGrid chart_msg;
  if (!chart_reader_.take(chart_msg)) return;
  auto received = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
  // A respawned chart node publishes the same chart again; planning goes on undisturbed.
  if (grid_ && same_chart(*received, *grid_)) return;
  grid_ = std::move(received);
  belief_msg_ = chart_msg;
  belief_published_ = route_published_ = false;
  planner_->set_environment(grid_, config_.episode);
  current_episode_ = -1;  // a new chart restarts planning (replaying the episode so far)
  log_.info("chart received: " + std::to_string(grid_->width()) + "x" +
            std::to_string(grid_->height()) + " cells");
}

PlannerApp::StepSample& PlannerApp::slot(std::uint32_t episode, std::uint32_t step) {
  if (static_cast<long long>(episode) < buffer_episode_) return discard_;
  if (static_cast<long long>(episode) > buffer_episode_) {
    buffer_episode_ = episode;
    for (auto& s : steps_) s.have_state = s.have_radar = false;
    newest_step_ = -1;
  }
  if (step >= steps_.size()) steps_.resize(step + 1);
  return steps_[step];
}

void PlannerApp::take_step() {
  while (state_reader_.take(incoming_state_)) {
    StepSample& s = slot(incoming_state_.episode(), incoming_state_.step());
    std::swap(s.state, incoming_state_);
    s.have_state = true;
    if (&s != &discard_) newest_step_ = std::max<long long>(newest_step_, s.state.step());
  }
  while (radar_reader_.take(incoming_radar_)) {
    StepSample& s = slot(incoming_radar_.episode(), incoming_radar_.step());
    std::swap(s.radar, incoming_radar_);
    s.have_radar = true;
    if (&s != &discard_) newest_step_ = std::max<long long>(newest_step_, s.radar.step());
  }
}

bool PlannerApp::step_complete() const {
  if (!grid_ || newest_step_ < 0) return false;
  const StepSample& s = steps_[static_cast<std::size_t>(newest_step_)];
  const bool answered = buffer_episode_ == current_episode_ && newest_step_ <= answered_step_;
  return s.have_state && s.have_radar && !answered;
}

bool PlannerApp::enough_cmd_readers() {
  const auto enough = [this] { return cmd_writer_.matched() >= config_.wait_for_readers; };
  if (enough()) {
    waiting_for_readers_.reset();
    return true;
  }
  const std::string what = std::to_string(config_.wait_for_readers) + " readers on " +
                           config_.names.resolve(dds::relative_topics::kCmd);
  if (!waiting_for_readers_) {
    log_.info("waiting for " + what);
    waiting_for_readers_.emplace();
  } else if (const auto waited = waiting_for_readers_->due()) {
    log_.warn("still waiting after " + std::to_string(*waited) + " s for " + what + ": " +
              std::to_string(cmd_writer_.matched()) + " matched; " + node_.peer_report());
  }
  // Back to the loop now and then: a newer step or chart may have come meanwhile.
  return node_.wait_for_matches(enough, 500ms);
}

void PlannerApp::begin_episode() {
  current_episode_ = buffer_episode_;
  answered_step_ = -1;
  const auto k = static_cast<std::size_t>(newest_step_);
  bool replay = k > 0;
  for (std::size_t j = 0; j < k && replay; ++j)
    replay = steps_[j].have_state && steps_[j].have_radar;
  // Without the earlier steps (an episode longer than the simulator's history), the
  // best there is: the episode as if it began here.
  const StepSample& first = replay || k == 0 ? steps_[0] : steps_[k];
  const core::Cell start{first.state.cell_x(), first.state.cell_y()};
  const core::Cell goal{first.state.goal_x(), first.state.goal_y()};
  const planning::PlanStatus status = planner_->begin_episode(start, goal);
  if (!status.ok())
    log_.warn("episode " + std::to_string(current_episode_) + ": " + planning::to_string(status));
  // Every command of the episode carries why its plan failed, for the logger.
  cmd_.plan_status(static_cast<std::uint8_t>(status.code));
  cmd_.plan_message(status.message);
  // With publish_belief, each answered step publishes the route instead (stamped by its step).
  if (!config_.publish_belief && !planner_->global_plan().empty())
    plan_writer_.write(dds::to_path(*grid_, planner_->global_plan()));
  if (k == 0) return;
  if (!replay) {
    log_.warn("episode " + std::to_string(current_episode_) + ": joined at step " +
              std::to_string(k) + " without the steps before it; planning from here");
    return;
  }
  for (std::size_t j = 0; j < k; ++j) {
    dds::to_observation(steps_[j].state, steps_[j].radar, grid_->resolution(), obs_);
    planner_->next_action(obs_);  // answered before this planner started
  }
  log_.info("episode " + std::to_string(current_episode_) + ": joined at step " +
            std::to_string(k) + ", replayed the steps before it");
}

void PlannerApp::answer_step() {
  if (buffer_episode_ != current_episode_) begin_episode();
  const StepSample& s = steps_[static_cast<std::size_t>(newest_step_)];
  dds::to_observation(s.state, s.radar, grid_->resolution(), obs_);
  const auto t0 = std::chrono::steady_clock::now();
  const core::Action action = planner_->next_action(obs_);
  if (config_.print_stats) {
    decision_us_.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  cmd_.header().stamp(dds::now_msg());
  cmd_.header().frame_id("map");
  cmd_.episode(s.state.episode());
  cmd_.step(s.state.step());
  cmd_.action(static_cast<std::uint8_t>(action));
  // Before the command: the simulator's next step waits for it, so the loop does not
  // overtake these, and a recording holds each step's belief before its move.
  if (config_.publish_belief) {
    const auto p0 = std::chrono::steady_clock::now();
    publish_belief(s.state);
    if (config_.print_stats) {
      publish_us_.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - p0).count());
    }
  }
  cmd_writer_.write(cmd_);
  answered_step_ = newest_step_;
  // The move is out: what the next decision needs and this one did not is done now, while
  // the simulator steps (Planner::after_action()), so that decision does not wait for it.
  const auto a0 = std::chrono::steady_clock::now();
  planner_->after_action();
  if (config_.print_stats) {
    after_action_us_.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a0).count());
  }
}

void PlannerApp::publish_belief(const usv_msgs::msg::UsvState& state) {
  if (const core::BeliefMap* belief = planner_->belief_map();
      belief && belief->width() == grid_->width() && belief->height() == grid_->height()) {
    auto& data = belief_msg_.data();
    const std::size_t n = static_cast<std::size_t>(belief->width()) * belief->height();
    bool changed = !belief_published_ || data.size() != n;
    data.resize(n);
    // One pass that copies and compares: a scan changes a few cells, most steps none.
    std::size_t i = 0;
    for (int y = 0; y < belief->height(); ++y) {
      for (int x = 0; x < belief->width(); ++x, ++i) {
        const std::int8_t v = belief->value({x, y});
        changed = changed || data[i] != v;
        data[i] = v;
      }
    }
    if (changed) {
      belief_msg_.header().stamp(state.header().stamp());
      belief_writer_.write(belief_msg_);
      belief_published_ = true;
    }
  }
  std::vector<core::Cell> route = planner_->current_route();
  // An empty route is published once it replaces one (no way left), never by itself: a
  // planner without routes (greedy) publishes no plan.
  if ((route.empty() && !route_published_) || (route_published_ && route == published_route_))
    return;
  nav_msgs::msg::Path path = dds::to_path(*grid_, route);
  path.header().stamp(state.header().stamp());
  path.header().frame_id(belief_msg_.header().frame_id());
  for (auto& pose : path.poses()) pose.header(path.header());
  plan_writer_.write(path);
  published_route_ = std::move(route);
  route_published_ = true;
}

void PlannerApp::print_decision_stats() {
  if (!config_.print_stats || decision_us_.empty()) return;
  const std::size_t n = decision_us_.size();
  const double p50 = core::percentile(decision_us_, 0.5),
               p99 = core::percentile(decision_us_, 0.99);
  std::printf("decision_stats planner=%s decisions=%zu p50_us=%.2f p99_us=%.2f\n",
              planner_->type().c_str(), n, p50, p99);
  // The work after each move (Planner::after_action()): scans must come further apart than
  // decision plus this for no decision to wait.
  std::printf("after_action_stats steps=%zu p50_us=%.2f p99_us=%.2f\n", after_action_us_.size(),
              core::percentile(after_action_us_, 0.5), core::percentile(after_action_us_, 0.99));
  if (!publish_us_.empty()) {
    // What --publish-belief adds to each step: copying, comparing and writing belief and route.
    std::printf("publish_stats steps=%zu p50_us=%.2f p99_us=%.2f\n", publish_us_.size(),
                core::percentile(publish_us_, 0.5), core::percentile(publish_us_, 0.99));
  }
  std::fflush(stdout);
}

}  // namespace usv::graph
