#include "usv/planning/planner.hpp"

#include <cstdlib>

namespace usv::planning {

const char* status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kStartOutsideMap: return "start_outside_map";
    case PlanStatus::kGoalOutsideMap: return "goal_outside_map";
    case PlanStatus::kStartOccupied: return "start_occupied";
    case PlanStatus::kGoalOccupied: return "goal_occupied";
    case PlanStatus::kNoPath: return "no_path";
  }
  return "unknown";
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
