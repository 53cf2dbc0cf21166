#pragma once
// One interface for everything that chooses a move: classical planners compute a
// route when an episode starts and then follow it; learned policies choose each
// move from the observation. The simulator node and `usv eval` use only this.
#include <memory>
#include <string>
#include <vector>

#include "usv/core/episode.hpp"

namespace usv::planning {

// Status values, as OMPL's solve() and Nav2's planner exceptions name them: the hot
// path returns them instead of throwing.
enum class PlanStatus {
  kOk,
  kStartOutsideMap,
  kGoalOutsideMap,
  kStartOccupied,
  kGoalOccupied,
  kNoPath,
};
const char* status_name(PlanStatus status);

// Whether the radar image shows move `a` free, with the simulator's corner rule. Cells
// beyond the radar's reach count as free: a guess. (greedy, and the policy's shield)
bool radar_shows_free(const core::RadarImage& radar, core::Action a, const core::MotionRules& rules);

class Planner {
 public:
  virtual ~Planner() = default;

  // The registry type name ("astar", ...).
  virtual std::string type() const = 0;

  // The chart the planner may know in advance, and the rules of the episodes to come.
  // Called before the first episode and whenever the chart changes.
  virtual void set_environment(std::shared_ptr<const core::Grid> chart,
                               const core::EpisodeConfig& episode) = 0;

  // A new episode from `start` to `goal`; route planners search here.
  virtual PlanStatus begin_episode(core::Cell start, core::Cell goal) = 0;

  // The move to make now. Must return one of the 8 actions even when nothing good is
  // left (the episode then ends as the simulator decides).
  virtual core::Action next_action(const core::Observation& observation) = 0;

  // The route found by begin_episode, start to goal; empty for reactive planners.
  virtual const std::vector<core::Cell>& global_plan() const;
};

}  // namespace usv::planning
