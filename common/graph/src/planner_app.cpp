#include "usv/graph/planner_app.hpp"

#include <algorithm>
#include <cstdio>

#include "usv/core/percentile.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"

namespace usv::graph {

static_assert(static_cast<int>(planning::PlanCode::kNoPath) ==
                  usv_msgs::msg::MoveCommand_Constants::PLAN_NO_PATH,
              "planning::PlanCode and the PLAN_* values of MoveCommand.idl must agree");

using namespace std::chrono_literals;

PlannerApp::PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner)
    : config_(config),
      planner_(std::move(planner)),
      node_("planner", config.domain_id),
      log_(node_),
      chart_reader_(node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
          dds::topics::kChart, dds::profiles::kLatchedReader)),
      state_reader_(node_.make_reader<usv_msgs::msg::UsvStatePubSubType>(
          dds::topics::kState, dds::profiles::kLockstepReader)),
      radar_reader_(node_.make_reader<usv_msgs::msg::RadarScanPubSubType>(
          dds::topics::kRadar, dds::profiles::kLockstepReader)),
      cmd_writer_(node_.make_writer<usv_msgs::msg::MoveCommandPubSubType>(
          dds::topics::kCmd, dds::profiles::kLockstepWriter)),
      plan_writer_(node_.make_writer<nav_msgs::msg::PathPubSubType>(
          dds::topics::kPlan, dds::profiles::kLatchedWriter)) {}

int PlannerApp::run() {
  log_.info("planner " + planner_->type() + " ready, waiting for the chart on /usv/chart");
  while (!node_.stopping()) {
    take_chart();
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
  grid_ = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
  planner_->set_environment(grid_, config_.episode);
  current_episode_ = -1;  // a new chart restarts planning
  log_.info("chart received: " + std::to_string(grid_->width()) + "x" +
            std::to_string(grid_->height()) + " cells");
}

void PlannerApp::take_step() {
  while (state_reader_.take(incoming_state_)) {
    state_ = incoming_state_;
    have_state_ = true;
  }
  while (radar_reader_.take(incoming_radar_)) {
    radar_ = incoming_radar_;
    have_radar_ = true;
  }
}

bool PlannerApp::step_complete() const {
  return grid_ && have_state_ && have_radar_ && state_.episode() == radar_.episode() &&
         state_.step() == radar_.step();
}

bool PlannerApp::enough_cmd_readers() {
  const auto enough = [this] { return cmd_writer_.matched() >= config_.wait_for_readers; };
  if (enough()) return true;
  if (!told_waiting_) {
    log_.info("waiting for " + std::to_string(config_.wait_for_readers) + " readers on /usv/cmd");
    told_waiting_ = true;
  }
  // Back to the loop now and then: a newer step or chart may have come meanwhile.
  return node_.wait_for_matches(enough, 500ms);
}

void PlannerApp::answer_step() {
  if (static_cast<long long>(state_.episode()) != current_episode_) {
    current_episode_ = state_.episode();
    const core::Cell start{state_.cell_x(), state_.cell_y()};
    const core::Cell goal{state_.goal_x(), state_.goal_y()};
    const planning::PlanStatus status = planner_->begin_episode(start, goal);
    if (!status.ok())
      log_.warn("episode " + std::to_string(current_episode_) + ": " + planning::to_string(status));
    // Every command of the episode carries why its plan failed, for the logger.
    cmd_.plan_status(static_cast<std::uint8_t>(status.code));
    cmd_.plan_message(status.message);
    if (!planner_->global_plan().empty())
      plan_writer_.write(dds::to_path(*grid_, planner_->global_plan()));
  }
  dds::to_observation(state_, radar_, grid_->resolution(), obs_);
  const auto t0 = std::chrono::steady_clock::now();
  const core::Action action = planner_->next_action(obs_);
  if (config_.print_stats) {
    decision_us_.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  cmd_.header().stamp(dds::now_msg());
  cmd_.header().frame_id("map");
  cmd_.episode(state_.episode());
  cmd_.step(state_.step());
  cmd_.action(static_cast<std::uint8_t>(action));
  cmd_writer_.write(cmd_);
  have_state_ = have_radar_ = false;
}

void PlannerApp::print_decision_stats() {
  if (!config_.print_stats || decision_us_.empty()) return;
  const std::size_t n = decision_us_.size();
  const double p50 = core::percentile(decision_us_, 0.5),
               p99 = core::percentile(decision_us_, 0.99);
  std::printf("decision_stats planner=%s decisions=%zu p50_us=%.2f p99_us=%.2f\n",
              planner_->type().c_str(), n, p50, p99);
  std::fflush(stdout);
}

}  // namespace usv::graph
