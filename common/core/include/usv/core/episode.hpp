#pragma once
// One episode of the USV on a chart: reset at a start and goal, then one step per
// move. The simulator node, `usv eval` and the trainers all run episodes through
// this class, so reward and dynamics have one source of truth.
#include <array>
#include <memory>
#include <stdexcept>
#include <vector>

#include "usv/core/actions.hpp"
#include "usv/core/grid.hpp"
#include "usv/core/motion.hpp"
#include "usv/core/radar.hpp"
#include "usv/core/reward.hpp"

namespace usv::core {

// What happens to a move that would leave the chart.
enum class EdgePolicy {
  kTerminate,  // it ends the episode as out_of_bounds, with the terminal penalty
  kMask,       // planners are told such moves are not allowed (Observation::allowed);
               // one taken anyway still ends the episode as out_of_bounds
};

struct EpisodeConfig {
  RewardConfig reward;
  RadarConfig radar;
  MotionRules motion;
  int step_limit = 400;
  EdgePolicy edge_policy = EdgePolicy::kTerminate;
};

// Everything a planner may see at one step.
struct Observation {
  Cell position;
  Cell goal;
  int step = 0;  // steps taken so far
  int step_limit = 0;
  RadarImage radar;
  double goal_distance_cells = 0.0;  // Euclidean, cell centres
  double goal_direction_rad = 0.0;   // atan2(dy, dx): 0 = east, counter-clockwise
  std::array<bool, kActionCount> allowed{};
  double resolution_m = 1.0;
};

struct StepResult {
  double reward = 0.0;
  Outcome outcome = Outcome::kRunning;
  MoveOutcome move = MoveOutcome::kMoved;
  Cell cell;  // where the USV is after the step (unchanged when blocked)
  bool done() const { return is_terminal(outcome); }
};

// A start or goal that no episode can use (off the chart, on land).
class EpisodeSetupError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

double cell_distance(Cell a, Cell b);

class Episode {
 public:
  Episode(std::shared_ptr<const Grid> grid, EpisodeConfig config);

  // Starts a new episode; throws EpisodeSetupError for a start or goal off the chart or
  // on land, or equal to each other.
  void reset(Cell start, Cell goal);
  // Applies one move. Throws std::logic_error after the episode has ended.
  StepResult step(Action action);

  const Observation& observation() const { return observation_; }
  const Grid& grid() const { return *grid_; }
  const std::shared_ptr<const Grid>& grid_ptr() const { return grid_; }
  const EpisodeConfig& config() const { return config_; }

  Cell start() const { return start_; }
  Cell goal() const { return goal_; }
  Cell position() const { return position_; }
  int steps() const { return steps_; }
  double episode_return() const { return return_; }
  double path_length_m() const { return path_length_m_; }
  Outcome outcome() const { return outcome_; }
  bool done() const { return is_terminal(outcome_); }
  // Cells occupied, from the start; a blocked move adds nothing.
  const std::vector<Cell>& path() const { return path_; }

 private:
  void observe();

  std::shared_ptr<const Grid> grid_;
  EpisodeConfig config_;
  Cell start_;
  Cell goal_;
  Cell position_;
  int steps_ = 0;
  double return_ = 0.0;
  double path_length_m_ = 0.0;
  Outcome outcome_ = Outcome::kTimeout;  // no episode running until reset()
  std::vector<Cell> path_;
  Observation observation_;
};

}  // namespace usv::core
