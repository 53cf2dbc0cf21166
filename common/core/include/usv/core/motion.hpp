#pragma once
// One rule for what a move does, binding the simulator and every planner alike.
#include <array>

#include "usv/core/actions.hpp"
#include "usv/core/grid.hpp"

namespace usv::core {

struct MotionRules {
  // A diagonal move needs both orthogonally adjacent cells to be water; otherwise it
  // is a collision (a real hull cannot slip between two touching islands).
  bool allow_corner_cutting = false;
};

enum class MoveOutcome { kMoved, kCollision, kOutOfBounds };

struct MoveResult {
  MoveOutcome outcome;
  Cell target;  // the cell the move aims at, even when it is blocked
};

MoveResult attempt_move(const Grid& grid, Cell from, Action action, const MotionRules& rules);

// True when attempt_move would give kMoved.
inline bool can_move(const Grid& grid, Cell from, Action action, const MotionRules& rules) {
  return attempt_move(grid, from, action, rules).outcome == MoveOutcome::kMoved;
}

// Which moves stay on the chart (the "mask" edge policy hides the others).
std::array<bool, kActionCount> in_bounds_moves(const Grid& grid, Cell from);

// Metres travelled by one move: resolution straight, sqrt(2) * resolution diagonal.
double step_length_m(Action action, double resolution_m);

}  // namespace usv::core
