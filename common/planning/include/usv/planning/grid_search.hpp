#pragma once
// Shortest paths on the chart's 8-connected grid under the motion rules, with
// straight steps costing one resolution and diagonal ones sqrt(2) resolutions.
#include <optional>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/core/motion.hpp"

namespace usv::planning {

struct SearchResult {
  std::vector<core::Cell> cells;  // start to goal inclusive
  double length_m = 0.0;
  long expanded = 0;  // nodes taken off the open list, for comparing A* with Dijkstra
};

// heuristic_weight 1: A* with the octile distance (admissible, so optimal);
// 0: Dijkstra. Returns nullopt when the goal cannot be reached. Start and goal must
// be water cells (checked by the caller). Ties break by cell index, so the result
// is deterministic.
std::optional<SearchResult> shortest_path(const core::Grid& grid, const core::MotionRules& rules,
                                          core::Cell start, core::Cell goal,
                                          double heuristic_weight);

// Dijkstra from `goal` over the whole grid: the shortest-path length in CELLS (1
// straight, sqrt(2) diagonal) from every cell to the goal, infinity where none is.
std::vector<double> distance_field_cells(const core::Grid& grid, const core::MotionRules& rules,
                                         core::Cell goal);

// Octile distance in metres: the length of the shortest 8-connected path on an
// empty grid.
double octile_distance_m(core::Cell a, core::Cell b, double resolution_m);

}  // namespace usv::planning
