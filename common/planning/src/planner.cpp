#include "usv/planning/planner.hpp"

#include <cstdlib>
#include <stdexcept>

namespace usv::planning {

namespace {
constexpr PlanCode kCodes[] = {PlanCode::kOk,
                               PlanCode::kStartOutsideMap,
                               PlanCode::kGoalOutsideMap,
                               PlanCode::kStartOccupied,
                               PlanCode::kGoalOccupied,
                               PlanCode::kNoPath};

std::string chart_size(const core::Grid& chart) {
  return std::to_string(chart.width()) + "x" + std::to_string(chart.height());
}
}  // namespace

const char* status_name(PlanCode code) {
  switch (code) {
    case PlanCode::kOk:
      return "ok";
    case PlanCode::kStartOutsideMap:
      return "start_outside_map";
    case PlanCode::kGoalOutsideMap:
      return "goal_outside_map";
    case PlanCode::kStartOccupied:
      return "start_occupied";
    case PlanCode::kGoalOccupied:
      return "goal_occupied";
    case PlanCode::kNoPath:
      return "no_path";
  }
  return "unknown";
}

PlanCode plan_code_from_name(const std::string& name) {
  std::string known;
  for (const PlanCode c : kCodes) {
    if (name == status_name(c)) return c;
    known += (known.empty() ? "" : ", ") + std::string(status_name(c));
  }
  throw std::invalid_argument("unknown plan status \"" + name + "\" (known: " + known + ")");
}

PlanStatus PlanStatus::no_path(core::Cell start, core::Cell goal, const core::Grid& chart) {
  return {PlanCode::kNoPath, "no water route from " + core::to_string(start) + " to " +
                                 core::to_string(goal) + " on the planner's " + chart_size(chart) +
                                 " chart"};
}

std::string to_string(const PlanStatus& status) {
  if (status.ok()) return status_name(status.code);
  return std::string(status_name(status.code)) + ": " + status.message;
}

PlanStatus check_start_goal(const core::Grid& chart, core::Cell start, core::Cell goal,
                            bool need_water) {
  const auto off = [&](const char* what, core::Cell c) {
    return std::string(what) + " " + core::to_string(c) + " is outside the planner's " +
           chart_size(chart) + " chart";
  };
  const auto not_water = [&](const char* what, core::Cell c) {
    const char* why = chart.value(c) < 0 ? " is unknown on" : " is on land on";
    return std::string(what) + " " + core::to_string(c) + why + " the planner's " +
           chart_size(chart) + " chart";
  };
  if (!chart.in_bounds(start)) return {PlanCode::kStartOutsideMap, off("start", start)};
  if (!chart.in_bounds(goal)) return {PlanCode::kGoalOutsideMap, off("goal", goal)};
  if (need_water && !chart.is_water(start))
    return {PlanCode::kStartOccupied, not_water("start", start)};
  if (need_water && !chart.is_water(goal))
    return {PlanCode::kGoalOccupied, not_water("goal", goal)};
  return PlanStatus::success();
}

const std::vector<core::Cell>& Planner::global_plan() const {
  static const std::vector<core::Cell> kNone;
  return kNone;
}

bool radar_shows_free(const core::RadarImage& radar, core::Action a, const core::MotionRules& rules) {
  const auto d = core::delta(a);
  auto free_at = [&](int dx, int dy) {
    if (std::abs(dx) > radar.half_size || std::abs(dy) > radar.half_size) return true;
    return radar.at(dx, dy) != core::kOccupied;
  };
  if (!free_at(d.dx, d.dy)) return false;
  if (core::is_diagonal(a) && !rules.allow_corner_cutting) return free_at(d.dx, 0) && free_at(0, d.dy);
  return true;
}

}  // namespace usv::planning
