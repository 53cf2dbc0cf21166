#pragma once
// Planners that search the known chart once per episode and then follow the route:
// A* (octile heuristic) and Dijkstra. Both are optimal; A* expands fewer cells.
#include "usv/planning/planner.hpp"

namespace usv::planning {

class RoutePlanner : public Planner {
 public:
  RoutePlanner(std::string type, double heuristic_weight);
  std::string type() const override { return type_; }
  void set_environment(std::shared_ptr<const core::Grid> chart,
                       const core::EpisodeConfig& episode) override;
  PlanStatus begin_episode(core::Cell start, core::Cell goal) override;
  core::Action next_action(const core::Observation& observation) override;
  const std::vector<core::Cell>& global_plan() const override { return route_; }

 private:
  PlanStatus plan_from(core::Cell from);

  std::string type_;
  double heuristic_weight_;
  std::shared_ptr<const core::Grid> chart_;
  core::MotionRules rules_;
  core::Cell goal_;
  std::vector<core::Cell> route_;
  std::size_t next_ = 1;  // index in route_ of the cell to move to next
};

}  // namespace usv::planning
