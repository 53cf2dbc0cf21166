#include "usv/planning/route_planners.hpp"

#include <stdexcept>

#include "usv/planning/grid_search.hpp"

namespace usv::planning {

RoutePlanner::RoutePlanner(std::string type, double heuristic_weight)
    : type_(std::move(type)), heuristic_weight_(heuristic_weight) {}

void RoutePlanner::set_environment(std::shared_ptr<const core::Grid> chart,
                                   const core::EpisodeConfig& episode) {
  chart_ = std::move(chart);
  rules_ = episode.motion;
  route_.clear();
}

PlanStatus RoutePlanner::begin_episode(core::Cell start, core::Cell goal) {
  if (!chart_) throw std::logic_error(type_ + ": begin_episode before set_environment");
  route_.clear();
  next_ = 1;
  goal_ = goal;
  PlanStatus status = check_start_goal(*chart_, start, goal, /*need_water=*/true);
  if (!status.ok()) return status;
  return plan_from(start);
}

PlanStatus RoutePlanner::plan_from(core::Cell from) {
  auto found = shortest_path(*chart_, rules_, from, goal_, heuristic_weight_);
  if (!found) return PlanStatus::no_path(from, goal_, *chart_);
  route_ = std::move(found->cells);
  next_ = 1;
  return PlanStatus::success();
}

core::Action RoutePlanner::next_action(const core::Observation& observation) {
  // Off the route (the simulator moved us elsewhere): search again from here.
  if (next_ >= route_.size() || route_[next_ - 1] != observation.position) {
    if (chart_ && chart_->is_water(observation.position) && !plan_from(observation.position).ok()) {
      route_.clear();
    }
  }
  if (next_ < route_.size()) {
    if (auto a = core::action_between(observation.position, route_[next_])) {
      ++next_;
      return *a;
    }
  }
  // No route: head straight for the goal; the episode ends as the simulator decides.
  const int dx = (observation.goal.x > observation.position.x) - (observation.goal.x < observation.position.x);
  const int dy = (observation.goal.y > observation.position.y) - (observation.goal.y < observation.position.y);
  const auto a = core::action_between(observation.position,
                                      {observation.position.x + dx, observation.position.y + dy});
  return a ? *a : core::Action::kEast;
}

}  // namespace usv::planning
