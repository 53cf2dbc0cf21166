#pragma once
// A reactive baseline with no route: each step takes the allowed move that brings
// the USV closest to the goal, preferring cells it has not visited yet (so it does
// not oscillate in a bay). It uses only what the radar shows, never the whole chart.
#include <unordered_map>

#include "usv/planning/planner.hpp"

namespace usv::planning {

class GreedyPlanner : public Planner {
 public:
  std::string type() const override { return "greedy"; }
  void set_environment(std::shared_ptr<const core::Grid> chart,
                       const core::EpisodeConfig& episode) override;
  PlanStatus begin_episode(core::Cell start, core::Cell goal) override;
  core::Action next_action(const core::Observation& observation) override;

 private:
  core::MotionRules rules_;
  std::unordered_map<long long, int> visits_;
};

}  // namespace usv::planning
