#include "usv/planning/planner.hpp"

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

}  // namespace usv::planning
