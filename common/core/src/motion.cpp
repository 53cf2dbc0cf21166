#include "usv/core/motion.hpp"

#include <cmath>

namespace usv::core {

MoveResult attempt_move(const Grid& grid, Cell from, Action action, const MotionRules& rules) {
  const Cell target = apply(from, action);
  if (!grid.in_bounds(target)) return {MoveOutcome::kOutOfBounds, target};
  if (!grid.is_water(target)) return {MoveOutcome::kCollision, target};
  if (is_diagonal(action) && !rules.allow_corner_cutting) {
    // Both cells beside the diagonal are in bounds whenever the target is.
    const Cell side_a{target.x, from.y};
    const Cell side_b{from.x, target.y};
    if (!grid.is_water(side_a) || !grid.is_water(side_b)) {
      return {MoveOutcome::kCollision, target};
    }
  }
  return {MoveOutcome::kMoved, target};
}

std::array<bool, kActionCount> in_bounds_moves(const Grid& grid, Cell from) {
  std::array<bool, kActionCount> ok{};
  for (int i = 0; i < kActionCount; ++i) ok[i] = grid.in_bounds(apply(from, static_cast<Action>(i)));
  return ok;
}

double step_length_m(Action action, double resolution_m) {
  return is_diagonal(action) ? std::sqrt(2.0) * resolution_m : resolution_m;
}

}  // namespace usv::core
