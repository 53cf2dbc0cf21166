#include "usv/planning/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>

namespace usv::planning {

double octile_distance_m(core::Cell a, core::Cell b, double resolution_m) {
  const double dx = std::abs(a.x - b.x);
  const double dy = std::abs(a.y - b.y);
  return resolution_m * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
}

std::optional<SearchResult> shortest_path(const core::Grid& grid, const core::MotionRules& rules,
                                          core::Cell start, core::Cell goal,
                                          double heuristic_weight) {
  const int n = grid.width() * grid.height();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(static_cast<std::size_t>(n), inf);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<char> closed(static_cast<std::size_t>(n), 0);
  struct Entry {
    double f;
    int index;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && index > o.index); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const double res = grid.resolution();
  const int s = grid.index(start);
  const int t = grid.index(goal);
  g[s] = 0.0;
  open.push({heuristic_weight * octile_distance_m(start, goal, res), s});
  SearchResult result;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.index]) continue;
    closed[e.index] = 1;
    ++result.expanded;
    if (e.index == t) break;
    const core::Cell c = grid.cell_at(e.index);
    for (int a = 0; a < core::kActionCount; ++a) {
      const auto action = static_cast<core::Action>(a);
      if (!core::can_move(grid, c, action, rules)) continue;
      const core::Cell nb = core::apply(c, action);
      const int j = grid.index(nb);
      if (closed[j]) continue;
      const double cand = g[e.index] + core::step_length_m(action, res);
      if (cand < g[j]) {
        g[j] = cand;
        parent[j] = e.index;
        open.push({cand + heuristic_weight * octile_distance_m(nb, goal, res), j});
      }
    }
  }
  if (!closed[t]) return std::nullopt;
  for (int i = t; i != -1; i = parent[i]) result.cells.push_back(grid.cell_at(i));
  std::reverse(result.cells.begin(), result.cells.end());
  result.length_m = g[t];
  return result;
}

}  // namespace usv::planning

namespace usv::planning {

std::vector<double> distance_field_cells(const core::Grid& grid, const core::MotionRules& rules,
                                         core::Cell goal) {
  const auto n = static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height());
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  if (!grid.is_water(goal)) return d;
  struct Entry {
    double d;
    int index;
    bool operator>(const Entry& o) const { return d > o.d || (d == o.d && index > o.index); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  d[static_cast<std::size_t>(grid.index(goal))] = 0.0;
  open.push({0.0, grid.index(goal)});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.d > d[static_cast<std::size_t>(e.index)]) continue;
    const core::Cell c = grid.cell_at(e.index);
    // Moves are symmetric under the corner rule, so "can move from c to nb" is "from nb to c".
    for (int a = 0; a < core::kActionCount; ++a) {
      const auto action = static_cast<core::Action>(a);
      if (!core::can_move(grid, c, action, rules)) continue;
      const auto j = static_cast<std::size_t>(grid.index(core::apply(c, action)));
      const double cand = e.d + core::step_length_m(action, 1.0);
      if (cand < d[j]) {
        d[j] = cand;
        open.push({cand, static_cast<int>(j)});
      }
    }
  }
  return d;
}

}  // namespace usv::planning
