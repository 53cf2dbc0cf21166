#include "usv/planning/greedy_planner.hpp"

#include <limits>

namespace usv::planning {

namespace {
long long key(core::Cell c) { return (static_cast<long long>(c.y) << 32) ^ static_cast<unsigned>(c.x); }

// Whether the radar image shows the move as free, with the same corner rule as
// the simulator. Cells beyond the radar's reach count as free: that is a guess.
bool looks_free(const core::RadarImage& radar, core::Action a, const core::MotionRules& rules) {
  const auto d = core::delta(a);
  auto free_at = [&](int dx, int dy) {
    if (std::abs(dx) > radar.half_size || std::abs(dy) > radar.half_size) return true;
    return radar.at(dx, dy) != core::kOccupied;
  };
  if (!free_at(d.dx, d.dy)) return false;
  if (core::is_diagonal(a) && !rules.allow_corner_cutting) {
    return free_at(d.dx, 0) && free_at(0, d.dy);
  }
  return true;
}
}  // namespace

void GreedyPlanner::set_environment(std::shared_ptr<const core::Grid>,
                                    const core::EpisodeConfig& episode) {
  rules_ = episode.motion;
}

PlanStatus GreedyPlanner::begin_episode(core::Cell start, core::Cell) {
  visits_.clear();
  visits_[key(start)] = 1;
  return PlanStatus::kOk;
}

core::Action GreedyPlanner::next_action(const core::Observation& obs) {
  core::Action best = core::Action::kEast;
  double best_score = std::numeric_limits<double>::infinity();
  for (int i = 0; i < core::kActionCount; ++i) {
    const auto a = static_cast<core::Action>(i);
    if (!obs.allowed[i] || !looks_free(obs.radar, a, rules_)) continue;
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
