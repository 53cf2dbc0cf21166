#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "usv/core/rng.hpp"
#include "usv/planning/grid_search.hpp"

using namespace usv;
using core::Cell;

namespace {
core::Grid random_grid(std::uint64_t seed, int w, int h, double land) {
  core::Rng rng(seed);
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h));
  for (auto& v : occ) v = rng.uniform01() < land ? 100 : 0;
  return core::Grid(w, h, 10.0, occ);
}

// Bellman-Ford from the start: slow, obviously right, and independent of A*.
std::vector<double> brute_force_distances(const core::Grid& g, const core::MotionRules& rules, Cell s) {
  const int n = g.width() * g.height();
  std::vector<double> d(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  d[g.index(s)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(d[i])) continue;
      for (int a = 0; a < core::kActionCount; ++a) {
        const auto act = static_cast<core::Action>(a);
        if (!core::can_move(g, g.cell_at(i), act, rules)) continue;
        const int j = g.index(core::apply(g.cell_at(i), act));
        const double c = d[i] + core::step_length_m(act, g.resolution());
        if (c < d[j] - 1e-9) {
          d[j] = c;
          changed = true;
        }
      }
    }
  }
  return d;
}

void check_path_is_legal(const core::Grid& g, const core::MotionRules& rules, const planning::SearchResult& r) {
  double len = 0;
  for (std::size_t k = 1; k < r.cells.size(); ++k) {
    const auto a = core::action_between(r.cells[k - 1], r.cells[k]);
    ASSERT_TRUE(a.has_value());
    ASSERT_TRUE(core::can_move(g, r.cells[k - 1], *a, rules));
    len += core::step_length_m(*a, g.resolution());
  }
  EXPECT_NEAR(len, r.length_m, 1e-9);
}
}  // namespace

TEST(GridSearch, AStarAndDijkstraMatchBruteForceOnRandomGrids) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto g = random_grid(seed, 14, 11, 0.3);
    for (bool corner : {false, true}) {
      core::MotionRules rules;
      rules.allow_corner_cutting = corner;
      core::Rng rng(seed * 13);
      Cell s{static_cast<int>(rng.uniform_int(14)), static_cast<int>(rng.uniform_int(11))};
      if (!g.is_water(s)) continue;
      const auto d = brute_force_distances(g, rules, s);
      for (int t = 0; t < 14 * 11; ++t) {
        const Cell goal = g.cell_at(t);
        if (!g.is_water(goal) || goal == s) continue;
        const auto astar = planning::shortest_path(g, rules, s, goal, 1.0);
        const auto dijkstra = planning::shortest_path(g, rules, s, goal, 0.0);
        if (!std::isfinite(d[t])) {
          EXPECT_FALSE(astar.has_value());
          EXPECT_FALSE(dijkstra.has_value());
          continue;
        }
        ASSERT_TRUE(astar && dijkstra) << "seed " << seed;
        EXPECT_NEAR(astar->length_m, d[t], 1e-9) << "seed " << seed << " goal " << core::to_string(goal);
        EXPECT_NEAR(dijkstra->length_m, d[t], 1e-9);
        check_path_is_legal(g, rules, *astar);
        check_path_is_legal(g, rules, *dijkstra);
        EXPECT_LE(astar->expanded, dijkstra->expanded);
      }
    }
  }
}

TEST(GridSearch, OctileDistanceIsTheEmptyGridOptimum) {
  const core::Grid g(10, 10, 2.0, std::vector<std::int8_t>(100, 0));
  const auto r = planning::shortest_path(g, {}, {0, 0}, {7, 3}, 1.0);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->length_m, planning::octile_distance_m({0, 0}, {7, 3}, 2.0), 1e-12);
  EXPECT_NEAR(r->length_m, 2.0 * (4 + 3 * std::sqrt(2.0)), 1e-12);
}
