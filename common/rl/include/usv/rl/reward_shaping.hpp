#pragma once

namespace usv::rl {

// What the trainer adds to the scenario's reward on every step (the `shaping:` block of a
// training config). Both terms are exact and cannot be gamed: the first sums to zero round
// any loop, the second is the path length the evaluation measures.
struct RewardShaping {
  // Potential-based shaping (Ng, Harada & Russell 1999): per_cell * (D(s) - D(s')), D the
  // geodesic distance to the goal in cells on the true chart (one Dijkstra per episode).
  // Unlike the straight-line r1 it points round islands. 0: off.
  double geodesic_per_cell = 0.0;
  // A cost per cell of path sailed (1 for a straight move, sqrt 2 for a diagonal). With
  // 8-connected moves the potential alone pays a zigzag (N, NE, NW, ...) exactly as much
  // as the straight line, because both take as many steps: this term makes the shorter
  // path in metres the better one. 0: off.
  double path_length_per_cell = 0.0;
};

}  // namespace usv::rl
