#pragma once
// One interface for everything that chooses a move: classical planners compute a
// route when an episode starts and then follow it; learned policies choose each
// move from the observation. The simulator node and `usv eval` use only this.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "usv/core/belief_map.hpp"
#include "usv/core/episode.hpp"

namespace usv::planning {

// What begin_episode found, as OMPL's solve() statuses and Nav2's planner exceptions
// name it: a code for programs and a message for people that names the cells ("start
// (3, 4) is on land on the planner's 10x8 chart"). The hot path returns it instead of
// throwing. The codes are the PLAN_* values of usv_msgs/MoveCommand.
enum class PlanCode : std::uint8_t {
  kOk = 0,
  kStartOutsideMap = 1,
  kGoalOutsideMap = 2,
  kStartOccupied = 3,
  kGoalOccupied = 4,
  kNoPath = 5,
};
const char* status_name(PlanCode code);  // "ok", "start_outside_map", ...
// Throws std::invalid_argument naming the value and the known names.
PlanCode plan_code_from_name(const std::string& name);

struct PlanStatus {
  PlanCode code = PlanCode::kOk;
  std::string message;  // empty when ok

  bool ok() const { return code == PlanCode::kOk; }
  bool operator==(const PlanStatus& o) const { return code == o.code && message == o.message; }
  bool operator!=(const PlanStatus& o) const { return !(*this == o); }

  static PlanStatus success() { return {}; }
  static PlanStatus no_path(core::Cell start, core::Cell goal, const core::Grid& chart);
};

// "ok", or the code and the message: "no_path: no water route from ...".
std::string to_string(const PlanStatus& status);

// The first of: start or goal off `chart`, and (with `need_water`) start or goal on land
// there; ok if none. `chart` is the planner's chart, which may be only believed.
PlanStatus check_start_goal(const core::Grid& chart, core::Cell start, core::Cell goal,
                            bool need_water);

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
  // Once the move of next_action() is out, before the next observation: work the next
  // decision needs and this one did not (a route repriced by what the scan showed, under
  // RouteCosts::defer_repricing), done while the vessel moves. A planner must give the same
  // moves whether or not this is called: uncalled, the work falls to its next decision.
  virtual void after_action() {}

  // The route found by begin_episode, start to goal; empty for reactive planners.
  virtual const std::vector<core::Cell>& global_plan() const;

  // For pictures (the episode video): what the planner believes of the chart now, after
  // the last observation it was given; null for planners without a memory.
  virtual const core::BeliefMap* belief_map() const { return nullptr; }
  // For pictures: the route the planner means to follow from where it stands now
  // (global_plan() unless it replans); empty for reactive planners. Computed on demand,
  // so the hot path does not pay for it.
  virtual std::vector<core::Cell> current_route() const { return global_plan(); }
};

}  // namespace usv::planning
