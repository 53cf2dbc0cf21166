#include "usv/core/episode.hpp"

#include <cmath>

namespace usv::core {

double cell_distance(Cell a, Cell b) {
  return std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
}

Episode::Episode(std::shared_ptr<const Grid> grid, EpisodeConfig config)
    : grid_(std::move(grid)), config_(config) {
  if (!grid_) throw std::invalid_argument("Episode needs a grid");
  if (config_.step_limit <= 0) {
    throw std::invalid_argument("step_limit must be positive, got " +
                                std::to_string(config_.step_limit));
  }
}

namespace {
void check_endpoint(const Grid& grid, Cell c, const char* what) {
  if (!grid.in_bounds(c)) {
    throw EpisodeSetupError(std::string(what) + " " + to_string(c) + " is off the chart (" +
                            std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
                            " cells)");
  }
  if (!grid.is_water(c)) {
    throw EpisodeSetupError(std::string(what) + " " + to_string(c) + " is on land");
  }
}
}  // namespace

void Episode::reset(Cell start, Cell goal) {
  check_endpoint(*grid_, start, "start");
  check_endpoint(*grid_, goal, "goal");
  if (start == goal) throw EpisodeSetupError("start and goal are the same cell " + to_string(start));
  start_ = start;
  goal_ = goal;
  position_ = start;
  steps_ = 0;
  return_ = 0.0;
  path_length_m_ = 0.0;
  outcome_ = Outcome::kRunning;
  path_.clear();
  path_.push_back(start);
  observe();
}

StepResult Episode::step(Action action) {
  if (done()) throw std::logic_error("Episode::step called after the episode ended");
  const MoveResult move = attempt_move(*grid_, position_, action, config_.motion);
  const double d_prev = cell_distance(position_, goal_);
  const double d_now = cell_distance(move.target, goal_);

  Outcome event = Outcome::kRunning;
  if (move.outcome == MoveOutcome::kOutOfBounds) {
    event = Outcome::kOutOfBounds;
  } else if (move.outcome == MoveOutcome::kCollision) {
    event = Outcome::kCollision;
  } else {
    position_ = move.target;
    path_.push_back(position_);
    path_length_m_ += step_length_m(action, grid_->resolution());
    if (d_now <= config_.reward.goal_tolerance_cells) event = Outcome::kGoal;
  }
  const double reward = step_reward(config_.reward, d_prev, d_now, event);
  ++steps_;
  return_ += reward;
  if (event == Outcome::kRunning && steps_ >= config_.step_limit) event = Outcome::kTimeout;
  outcome_ = event;
  observe();
  return {reward, event, move.outcome, position_};
}

void Episode::observe() {
  Observation& o = observation_;
  o.position = position_;
  o.goal = goal_;
  o.step = steps_;
  o.step_limit = config_.step_limit;
  o.resolution_m = grid_->resolution();
  radar_scan_into(*grid_, position_, config_.radar, o.radar);
  o.goal_distance_cells = cell_distance(position_, goal_);
  o.goal_direction_rad = std::atan2(static_cast<double>(goal_.y - position_.y),
                                    static_cast<double>(goal_.x - position_.x));
  if (config_.edge_policy == EdgePolicy::kMask) {
    o.allowed = in_bounds_moves(*grid_, position_);
  } else {
    o.allowed.fill(true);
  }
}

}  // namespace usv::core
