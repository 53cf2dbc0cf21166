#include "usv/graph/planner_app.hpp"

#include <thread>

#include <algorithm>
#include <cstdio>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"
#include "usv/dds/rosout.hpp"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace usv::graph {

static_assert(static_cast<int>(planning::PlanCode::kNoPath) == usv_msgs::msg::MoveCommand_Constants::PLAN_NO_PATH,
              "planning::PlanCode and the PLAN_* values of MoveCommand.idl must agree");

using namespace std::chrono_literals;

PlannerApp::PlannerApp(const PlannerAppConfig& config, std::unique_ptr<planning::Planner> planner)
    : config_(config), planner_(std::move(planner)), node_("planner", config.domain_id) {}

int PlannerApp::run() {
  dds::RosoutLogger log(node_);
  auto chart_reader = node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
      dds::topics::kChart, dds::profiles::kLatchedReader);
  auto state_reader = node_.make_reader<usv_msgs::msg::UsvStatePubSubType>(
      dds::topics::kState, dds::profiles::kLockstepReader);
  auto radar_reader = node_.make_reader<usv_msgs::msg::RadarScanPubSubType>(
      dds::topics::kRadar, dds::profiles::kLockstepReader);
  auto cmd_writer = node_.make_writer<usv_msgs::msg::MoveCommandPubSubType>(
      dds::topics::kCmd, dds::profiles::kLockstepWriter);
  auto plan_writer = node_.make_writer<nav_msgs::msg::PathPubSubType>(dds::topics::kPlan,
                                                                      dds::profiles::kLatchedWriter);
  log.info("planner " + planner_->type() + " ready, waiting for the chart on /usv/chart");

  std::shared_ptr<const core::Grid> grid;
  nav_msgs::msg::OccupancyGrid chart_msg;
  usv_msgs::msg::UsvState state, incoming_state;
  usv_msgs::msg::RadarScan radar, incoming_radar;
  bool have_state = false, have_radar = false;
  long long current_episode = -1;
  core::Observation obs;
  usv_msgs::msg::MoveCommand cmd;
  std::vector<double> decision_us;
  bool told_waiting = false;

  while (!node_.stopping()) {
    node_.wait({&chart_reader.data_condition(), &state_reader.data_condition(),
                &radar_reader.data_condition()},
               500ms);
    if (chart_reader.take(chart_msg)) {
      grid = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
      planner_->set_environment(grid, config_.episode);
      current_episode = -1;  // a new chart restarts planning
      log.info("chart received: " + std::to_string(grid->width()) + "x" + std::to_string(grid->height()) + " cells");
    }
    // Keep the newest state and radar; a step is answered when both have arrived.
    while (state_reader.take(incoming_state)) {
      state = incoming_state;
      have_state = true;
    }
    while (radar_reader.take(incoming_radar)) {
      radar = incoming_radar;
      have_radar = true;
    }
    if (!grid || !have_state || !have_radar) continue;
    if (state.episode() != radar.episode() || state.step() != radar.step()) continue;
    if (cmd_writer.matched() < config_.wait_for_readers) {
      if (!told_waiting) {
        log.info("waiting for " + std::to_string(config_.wait_for_readers) + " readers on /usv/cmd");
        told_waiting = true;
      }
      std::this_thread::sleep_for(10ms);  // the step stays pending; nothing else to wait on
      continue;
    }

    if (static_cast<long long>(state.episode()) != current_episode) {
      current_episode = state.episode();
      const core::Cell start{state.cell_x(), state.cell_y()};
      const core::Cell goal{state.goal_x(), state.goal_y()};
      const planning::PlanStatus status = planner_->begin_episode(start, goal);
      if (!status.ok()) log.warn("episode " + std::to_string(current_episode) + ": " + planning::to_string(status));
      cmd.plan_status(static_cast<std::uint8_t>(status.code));
      cmd.plan_message(status.message);
      if (!planner_->global_plan().empty()) plan_writer.write(dds::to_path(*grid, planner_->global_plan()));
    }
    dds::to_observation(state, radar, grid->resolution(), obs);
    const auto t0 = std::chrono::steady_clock::now();
    const core::Action action = planner_->next_action(obs);
    if (config_.print_stats) {
      decision_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    cmd.header().stamp(dds::now_msg());
    cmd.header().frame_id("map");
    cmd.episode(state.episode());
    cmd.step(state.step());
    cmd.action(static_cast<std::uint8_t>(action));
    cmd_writer.write(cmd);
    have_state = have_radar = false;
  }
  if (config_.print_stats && !decision_us.empty()) {
    std::sort(decision_us.begin(), decision_us.end());
    const std::size_t n = decision_us.size();
    std::printf("decision_stats planner=%s decisions=%zu p50_us=%.2f p99_us=%.2f\n", planner_->type().c_str(), n,
                decision_us[n / 2], decision_us[std::min(n - 1, n * 99 / 100)]);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace usv::graph
