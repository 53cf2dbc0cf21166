#include "usv/planning/greedy_planner.hpp"

#include <limits>

namespace usv::planning {

namespace {
long long key(core::Cell c) { return (static_cast<long long>(c.y) << 32) ^ static_cast<unsigned>(c.x); }

}  // namespace

void GreedyPlanner::set_environment(std::shared_ptr<const core::Grid>,
                                    const core::EpisodeConfig& episode) {
  rules_ = episode.motion;
}

PlanStatus GreedyPlanner::begin_episode(core::Cell start, core::Cell) {
  visits_.clear();
  visits_[key(start)] = 1;
  return PlanStatus::success();
}

core::Action GreedyPlanner::next_action(const core::Observation& obs) {
  core::Action best = core::Action::kEast;
  double best_score = std::numeric_limits<double>::infinity();
  for (int i = 0; i < core::kActionCount; ++i) {
    const auto a = static_cast<core::Action>(i);
    if (!obs.allowed[i] || !radar_shows_free(obs.radar, a, rules_)) continue;
    const core::Cell next = core::apply(obs.position, a);
    const auto it = visits_.find(key(next));
    const int seen = it == visits_.end() ? 0 : it->second;
    // Each earlier visit costs more than any distance gain within one step.
    const double score = core::cell_distance(next, obs.goal) + 3.0 * seen;
    if (score < best_score) {
      best_score = score;
      best = a;
    }
  }
  ++visits_[key(core::apply(obs.position, best))];
  return best;
}

}  // namespace usv::planning
