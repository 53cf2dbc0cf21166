#include "usv/planning/dstar_lite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "usv/core/belief_map.hpp"
#include "usv/core/components.hpp"
#include "usv/core/episode.hpp"
#include "usv/core/rng.hpp"
#include "usv/planning/grid_search.hpp"

using namespace usv;
using core::Cell;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

core::Grid random_grid(core::Rng& rng, int w, int h, double land) {
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h));
  for (auto& v : occ) v = rng.uniform01() < land ? core::kOccupied : core::kFree;
  return core::Grid(w, h, 10.0, occ);
}

// A believed chart made from the truth: some cells flipped, some unknown.
core::Grid outdated(const core::Grid& truth, core::Rng& rng) {
  auto occ = truth.occupancy();
  for (auto& v : occ) {
    const double u = rng.uniform01();
    if (u < 0.15)
      v = v == core::kFree ? core::kOccupied : core::kFree;
    else if (u < 0.30)
      v = core::kUnknown;
  }
  return core::Grid(truth.width(), truth.height(), truth.resolution(), occ);
}

// A chart of the same geometry with nothing known.
std::shared_ptr<const core::Grid> all_unknown(const core::Grid& truth) {
  return std::make_shared<const core::Grid>(
      truth.width(), truth.height(), truth.resolution(),
      std::vector<std::int8_t>(truth.occupancy().size(), core::kUnknown));
}

// Bellman-Ford towards the goal on the belief (unknown = free, the goal always free):
// slow, obviously right, and independent of D* Lite. Distances in cells.
double brute_force_cost(const core::BeliefMap& belief, const core::MotionRules& rules, Cell from,
                        Cell goal) {
  core::Grid g = belief.optimistic_grid();
  auto occ = g.occupancy();
  occ[static_cast<std::size_t>(g.index(goal))] = core::kFree;
  g = core::Grid(g.width(), g.height(), 1.0, occ);
  const int n = g.width() * g.height();
  std::vector<double> d(static_cast<std::size_t>(n), kInf);
  d[static_cast<std::size_t>(g.index(goal))] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(d[i])) continue;
      for (int a = 0; a < core::kActionCount; ++a) {
        const auto act = static_cast<core::Action>(a);
        if (!core::can_move(g, g.cell_at(i), act, rules)) continue;
        const int j = g.index(core::apply(g.cell_at(i), act));
        const double c = d[i] + core::step_length_m(act, 1.0);
        if (c < d[j] - 1e-12) {
          d[j] = c;
          changed = true;
        }
      }
    }
  }
  return d[static_cast<std::size_t>(g.index(from))];
}

// A connected start/goal pair on the truth, or nothing.
bool pick_pair(const core::Grid& truth, const core::MotionRules& rules, core::Rng& rng, Cell& s,
               Cell& g) {
  const core::WaterComponents comps(truth, rules);
  for (int tries = 0; tries < 200; ++tries) {
    s = {static_cast<int>(rng.uniform01() * truth.width()),
         static_cast<int>(rng.uniform01() * truth.height())};
    g = {static_cast<int>(rng.uniform01() * truth.width()),
         static_cast<int>(rng.uniform01() * truth.height())};
    if (s != g && comps.connected(s, g)) return true;
  }
  return false;
}

// Sails `planner` from `s` to `g` on `truth`, its chart `believed`, calling
// check(observation, action) after every decision and before the move (the observation's
// position is the USV's cell), and stops at the first fatal failure. Returns the steps
// sailed; `outcome` (when given) gets the episode's.
int sail(planning::Planner& planner, const std::shared_ptr<const core::Grid>& truth,
         const std::shared_ptr<const core::Grid>& believed, const core::EpisodeConfig& cfg, Cell s,
         Cell g,
         const std::function<void(const core::Observation& seen, core::Action action)>& check,
         core::Outcome* outcome = nullptr) {
  core::Episode ep(truth, cfg);
  ep.reset(s, g);
  planner.set_environment(believed, cfg);
  EXPECT_TRUE(planner.begin_episode(s, g).ok());
  while (!ep.done() && !::testing::Test::HasFatalFailure()) {
    const auto action = planner.next_action(ep.observation());
    check(ep.observation(), action);
    ep.step(action);
  }
  if (outcome) *outcome = ep.outcome();
  return ep.steps();
}

// D* Lite's cost from the USV against a brute force's: both infinite, or equal.
void expect_cost(double got, double expect, const std::string& where) {
  if (std::isinf(expect))
    ASSERT_TRUE(std::isinf(got)) << where;
  else
    ASSERT_NEAR(got, expect, 1e-9) << where;
}

// An episode on a random truth (a quarter land) with a chart of it 15 % flipped and 15 %
// unknown, a 3x3 radar and 200 steps; nothing when no connected pair was found.
struct OutdatedEpisode {
  std::shared_ptr<const core::Grid> truth, believed;
  core::EpisodeConfig cfg;
  Cell start, goal;
};
std::optional<OutdatedEpisode> outdated_episode(std::uint64_t seed, int w, int h) {
  core::Rng rng(seed);
  OutdatedEpisode e;
  e.truth = std::make_shared<const core::Grid>(random_grid(rng, w, h, 0.25));
  e.believed = std::make_shared<const core::Grid>(outdated(*e.truth, rng));
  e.cfg.radar.range_m = 15.0;
  e.cfg.step_limit = 200;
  if (!pick_pair(*e.truth, e.cfg.motion, rng, e.start, e.goal)) return std::nullopt;
  return e;
}

// What the planner's route pays now for each charted land cell no scan has shown.
std::vector<double> charted_land_prices(const planning::DStarLitePlanner& planner,
                                        const core::Grid& believed) {
  std::vector<double> out;
  for (int i = 0; i < believed.width() * believed.height(); ++i)
    if (believed.value(believed.cell_at(i)) >= core::kWaterBelow)
      out.push_back(planner.memory().unseen_land_cost(believed.cell_at(i)));
  return out;
}
}  // namespace

// Every step of real episodes on outdated charts: after the repair, D* Lite's cost from
// the USV equals a brute-force search on the same belief, and its move lies on such a
// shortest route.
TEST(DStarLite, RepairedCostsMatchBruteForceAtEveryStepOfOutdatedChartEpisodes) {
  int episodes = 0, steps = 0, goals = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    core::Rng rng(seed);
    const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 16, 12, 0.25));
    const auto believed = std::make_shared<const core::Grid>(outdated(*truth, rng));
    for (bool corner : {false, true}) {
      core::EpisodeConfig cfg;
      cfg.motion.allow_corner_cutting = corner;
      cfg.radar.range_m = 15.0;  // 1 cell on 10 m cells: 3x3
      cfg.step_limit = 200;
      Cell s, g;
      if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
      planning::DStarLitePlanner planner;
      core::Outcome outcome;
      ++episodes;
      steps += sail(
          planner, truth, believed, cfg, s, g,
          [&](const core::Observation& seen, core::Action action) {
            const Cell here = seen.position;
            const std::string where = "seed " + std::to_string(seed);
            const double expect = brute_force_cost(planner.belief(), cfg.motion, here, g);
            expect_cost(planner.search().cost_to_goal(here), expect, where);
            if (std::isinf(expect)) return;
            // The move lies on a shortest route.
            const double via =
                brute_force_cost(planner.belief(), cfg.motion, core::apply(here, action), g);
            ASSERT_NEAR(core::step_length_m(action, 1.0) + via, expect, 1e-9) << where;
          },
          &outcome);
      // Unknown is free and the truth is connected: an optimist always gets there.
      EXPECT_EQ(outcome, core::Outcome::kGoal) << "seed " << seed;
      goals += outcome == core::Outcome::kGoal;
    }
  }
  EXPECT_GT(episodes, 40);
  EXPECT_GT(steps, 300);
  EXPECT_EQ(goals, episodes);
}

TEST(DStarLite, OnAKnownChartTheFirstRouteIsAsShortAsAStar) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    core::Rng rng(seed + 100);
    const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 20, 15, 0.3));
    core::EpisodeConfig cfg;
    Cell s, g;
    if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
    planning::DStarLitePlanner planner;
    planner.set_environment(truth, cfg);
    ASSERT_TRUE(planner.begin_episode(s, g).ok());
    const auto astar = planning::shortest_path(*truth, cfg.motion, s, g, 1.0);
    ASSERT_TRUE(astar.has_value());
    EXPECT_NEAR(planner.search().cost_to_goal(s) * truth->resolution(), astar->length_m, 1e-9);
    EXPECT_EQ(planner.global_plan().front(), s);
    EXPECT_EQ(planner.global_plan().back(), g);
  }
}

// tie_break goal_bearing chooses another of the search's equally short moves, never a
// longer one: on known random charts its episodes are as short as A*'s; on open water,
// where many routes are equally short, it keeps nearer the straight line to the goal than
// the lowest action index does.
TEST(DStarLite, TheGoalBearingTieBreakSailsAsShortAndNearerTheStraightLine) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    core::Rng rng(seed + 300);
    const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 20, 15, 0.3));
    core::EpisodeConfig cfg;
    cfg.step_limit = 400;
    Cell s, g;
    if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
    planning::DStarLitePlanner planner({}, planning::TieBreak::kGoalBearing);
    planner.set_environment(truth, cfg);
    ASSERT_TRUE(planner.begin_episode(s, g).ok());
    core::Episode ep(truth, cfg);
    ep.reset(s, g);
    while (!ep.done()) ep.step(planner.next_action(ep.observation()));
    ASSERT_EQ(ep.outcome(), core::Outcome::kGoal) << "seed " << seed;
    const auto astar = planning::shortest_path(*truth, cfg.motion, s, g, 1.0);
    EXPECT_NEAR(ep.path_length_m(), astar->length_m, 1e-9) << "seed " << seed;
  }
  const auto open =
      std::make_shared<const core::Grid>(30, 30, 10.0, std::vector<std::int8_t>(900, core::kFree));
  core::EpisodeConfig cfg;
  const Cell s{2, 3}, g{26, 11};
  auto widest_gap = [&](planning::TieBreak tie) {
    planning::DStarLitePlanner planner({}, tie);
    planner.set_environment(open, cfg);
    EXPECT_TRUE(planner.begin_episode(s, g).ok());
    core::Episode ep(open, cfg);
    ep.reset(s, g);
    while (!ep.done()) ep.step(planner.next_action(ep.observation()));
    EXPECT_EQ(ep.outcome(), core::Outcome::kGoal);
    // The farthest any cell of the path lies from the line through start and goal, in cells.
    const double dx = g.x - s.x, dy = g.y - s.y;
    double widest = 0.0;
    for (const Cell c : ep.path())
      widest = std::max(widest, std::abs(dy * (c.x - s.x) - dx * (c.y - s.y)) / std::hypot(dx, dy));
    return widest;
  };
  EXPECT_LT(widest_gap(planning::TieBreak::kGoalBearing), 2.0);
  EXPECT_GT(widest_gap(planning::TieBreak::kActionOrder), 4.0);
}

TEST(DStarLite, TheGoalBearingTieBreakTakesTheLeastAwayMoveOutOfAPocket) {
  // The USV in a walled box whose one opening lies 5 cells west and 1 north or south of it,
  // the goal 12 cells east outside: west and the diagonal to the opening are equally short,
  // both head away from the goal, and the diagonal less so (cosine -0.71 against -1).
  for (const int side : {-1, 1}) {
    std::vector<std::int8_t> cells(30 * 15, core::kFree);
    const auto set = [&](int x, int y) {
      cells[static_cast<std::size_t>(y * 30 + x)] = core::kOccupied;
    };
    for (int x = 10; x <= 20; ++x) set(x, 2), set(x, 12);
    for (int y = 2; y <= 12; ++y) set(20, y);
    for (int y = 2; y <= 12; ++y)
      if (y != 7 + side) set(10, y);
    const auto chart = std::make_shared<const core::Grid>(30, 15, 10.0, cells);
    core::EpisodeConfig cfg;
    const Cell s{15, 7}, g{27, 7};
    planning::DStarLitePlanner planner({}, planning::TieBreak::kGoalBearing);
    planner.set_environment(chart, cfg);
    ASSERT_TRUE(planner.begin_episode(s, g).ok());
    core::Episode ep(chart, cfg);
    ep.reset(s, g);
    const auto first = core::apply(s, planner.next_action(ep.observation()));
    EXPECT_EQ(first, (Cell{14, 7 + side})) << "opening on side " << side;
  }
}

TEST(DStarLite, WithEverythingUnknownItStillReachesTheGoalByScanning) {
  core::Rng rng(7);
  const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 30, 20, 0.2));
  const auto unknown = all_unknown(*truth);
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 25.0;
  cfg.step_limit = 600;
  Cell s, g;
  ASSERT_TRUE(pick_pair(*truth, cfg.motion, rng, s, g));
  core::Episode ep(truth, cfg);
  ep.reset(s, g);
  planning::DStarLitePlanner planner;
  planner.set_environment(unknown, cfg);
  planner.begin_episode(s, g);
  while (!ep.done()) ep.step(planner.next_action(ep.observation()));
  // A blocked move would have ended the episode as a collision.
  EXPECT_EQ(ep.outcome(), core::Outcome::kGoal);
  EXPECT_GT(planner.search().expanded(), 0);
}

// Larger charts, a wider radar and nothing known at the start: long stretches of steps
// in which the scan changes little, and repairs that reach far. Checked against Dijkstra
// (planning::distance_field_cells on the same belief), which shares no code with D* Lite.
TEST(DStarLite, RepairedCostsMatchDijkstraOnLargerUnknownCharts) {
  int steps = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    core::Rng rng(seed + 500);
    const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 40, 30, 0.2));
    const auto unknown = all_unknown(*truth);
    core::EpisodeConfig cfg;
    cfg.radar.range_m = 25.0;  // 5x5
    cfg.step_limit = 500;
    Cell s, g;
    if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
    core::Episode ep(truth, cfg);
    ep.reset(s, g);
    planning::DStarLitePlanner planner;
    planner.set_environment(unknown, cfg);
    planner.begin_episode(s, g);
    while (!ep.done()) {
      const auto action = planner.next_action(ep.observation());
      auto occ = planner.belief().optimistic_grid().occupancy();
      occ[static_cast<std::size_t>(truth->index(g))] = core::kFree;
      const core::Grid belief(truth->width(), truth->height(), 1.0, occ);
      const auto field = planning::distance_field_cells(belief, cfg.motion, g);
      const double expect = field[static_cast<std::size_t>(truth->index(ep.position()))];
      ASSERT_NEAR(planner.search().cost_to_goal(ep.position()), expect, 1e-9)
          << "seed " << seed << " step " << ep.steps();
      ep.step(action);
      ++steps;
    }
    EXPECT_EQ(ep.outcome(), core::Outcome::kGoal) << "seed " << seed;
  }
  EXPECT_GT(steps, 150);
}

namespace {
// Bellman-Ford towards the goal with RouteCosts::unseen_land = `c` (0: a wall): a cell weighs 1
// (water, unknown, the goal), c (believed land no scan has shown) or is a wall (seen
// land); an edge costs its length times the mean of its two cells' weights, a diagonal
// needing both corners crossable unless corners may be cut.
// `land_cost(x)` prices the unseen land cell x (default: c everywhere), `unknown_cost(x)`
// the unknown cell x (default: 1).
double weighted_brute_force_cost(const core::BeliefMap& belief, const core::MotionRules& rules,
                                 double c, Cell from, Cell goal,
                                 const std::function<double(Cell)>& land_cost = {},
                                 const std::function<double(Cell)>& unknown_cost = {}) {
  const int w = belief.width(), h = belief.height();
  auto weight = [&](Cell x) {
    if (!belief.in_bounds(x)) return kInf;
    if (x == goal) return 1.0;
    if (unknown_cost && belief.is_unknown(x)) return unknown_cost(x);
    if (belief.passable(x)) return 1.0;
    if (belief.seen(x) || (c == 0.0 && !land_cost)) return kInf;  // c = 0: the chart trusted
    return land_cost ? land_cost(x) : c;
  };
  std::vector<double> d(static_cast<std::size_t>(w * h), kInf);
  auto at = [&](Cell x) -> double& { return d[static_cast<std::size_t>(x.y * w + x.x)]; };
  at(goal) = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Cell u{x, y};
        if (!std::isfinite(at(u))) continue;
        for (int a = 0; a < core::kActionCount; ++a) {
          const auto act = static_cast<core::Action>(a);
          const auto dl = core::delta(act);
          const Cell v{x + dl.dx, y + dl.dy};
          if (!std::isfinite(weight(u)) || !std::isfinite(weight(v))) continue;
          if (core::is_diagonal(act) && !rules.allow_corner_cutting &&
              (!std::isfinite(weight({x + dl.dx, y})) || !std::isfinite(weight({x, y + dl.dy}))))
            continue;
          const double cost = at(u) + core::step_length_m(act, 1.0) * 0.5 * (weight(u) + weight(v));
          if (cost < at(v) - 1e-12) {
            at(v) = cost;
            changed = true;
          }
        }
      }
    }
  }
  return at(from);
}
}  // namespace

// The same outdated-chart episodes with charted land a prior, not a wall: after every
// repair the cost from the USV is the weighted brute force's, and the USV never runs
// aground (the radar shows each cell before the USV enters it).
TEST(DStarLite, WithACostForUnseenLandRepairedCostsMatchBruteForceAtEveryStep) {
  int episodes = 0, steps = 0;
  for (const double c : {1.0, 3.0, 32.0}) {
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      core::Rng rng(seed + 900);
      const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 16, 12, 0.25));
      const auto believed = std::make_shared<const core::Grid>(outdated(*truth, rng));
      for (bool corner : {false, true}) {
        core::EpisodeConfig cfg;
        cfg.motion.allow_corner_cutting = corner;
        cfg.radar.range_m = 15.0;
        cfg.step_limit = 200;
        Cell s, g;
        if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
        planning::DStarLitePlanner planner(planning::RouteCosts{c});
        core::Outcome outcome;
        ++episodes;
        steps += sail(
            planner, truth, believed, cfg, s, g,
            [&](const core::Observation& seen, core::Action) {
              const Cell here = seen.position;
              expect_cost(planner.search().cost_to_goal(here),
                          weighted_brute_force_cost(planner.belief(), cfg.motion, c, here, g),
                          "c " + std::to_string(c) + " seed " + std::to_string(seed));
            },
            &outcome);
        EXPECT_EQ(outcome, core::Outcome::kGoal) << "c " << c << " seed " << seed;
      }
    }
  }
  EXPECT_GT(episodes, 60);
  EXPECT_GT(steps, 500);
}

// A strait the chart shows closed (an outdated chart) but open in truth. Trusting the
// chart, the USV goes the long way round; with unseen land at a finite cost the route
// tries the strait, the radar shows it open, and the path is the true shortest one.
TEST(DStarLite, AnUnseenLandCostLetsTheRouteTryAStraitTheChartShowsClosed) {
  // 21 x 15: a wall at x = 10 from y = 0 to y = 13, open at y = 14 (the long way), and a
  // strait at y = 2 that is open in truth and land on the chart.
  const int w = 21, h = 15;
  std::vector<std::int8_t> truth_occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 14; ++y) truth_occ[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  auto chart_occ = truth_occ;
  truth_occ[static_cast<std::size_t>(2 * w + 10)] = core::kFree;
  const auto truth = std::make_shared<const core::Grid>(w, h, 10.0, truth_occ);
  const auto chart = std::make_shared<const core::Grid>(w, h, 10.0, chart_occ);
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 25.0;
  cfg.step_limit = 200;
  auto sail = [&](double c) {
    planning::DStarLitePlanner planner(planning::RouteCosts{c});
    planner.set_environment(chart, cfg);
    core::Episode ep(truth, cfg);
    ep.reset({2, 2}, {18, 2});
    EXPECT_TRUE(planner.begin_episode({2, 2}, {18, 2}).ok());
    while (!ep.done()) ep.step(planner.next_action(ep.observation()));
    EXPECT_EQ(ep.outcome(), core::Outcome::kGoal) << "c " << c;
    return ep.steps();
  };
  EXPECT_EQ(sail(8.0), 16);  // straight through the strait
  EXPECT_GE(sail(0.0), 24);  // round the end of the wall: 12 rows down and 12 up
}

// RouteCosts::unknown: a cell nothing has shown costs u. After every step the cost from
// the USV is still the brute force's, on outdated charts (some cells unknown) and on charts
// with every cell unknown, with the chart's land a wall or a prior.
TEST(DStarLite, WithACostForUnknownCellsRepairedCostsMatchBruteForceAtEveryStep) {
  int episodes = 0, steps = 0;
  struct Prices {
    double unknown, unseen_land;
  };
  for (const Prices p : {Prices{2.0, 0.0}, Prices{1.5, 0.0}, Prices{3.0, 32.0}}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      core::Rng rng(seed + 1700);
      const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 16, 12, 0.25));
      for (bool blank : {false, true}) {
        const auto believed =
            blank ? all_unknown(*truth) : std::make_shared<const core::Grid>(outdated(*truth, rng));
        core::EpisodeConfig cfg;
        cfg.motion.allow_corner_cutting = seed % 2 == 0;
        cfg.radar.range_m = seed % 3 == 0 ? 25.0 : 15.0;
        cfg.step_limit = 200;
        Cell s, g;
        if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
        planning::RouteCosts costs;
        costs.unseen_land = p.unseen_land;
        costs.unknown = p.unknown;
        planning::DStarLitePlanner planner(costs);
        core::Outcome outcome;
        ++episodes;
        steps += sail(
            planner, truth, believed, cfg, s, g,
            [&](const core::Observation& seen, core::Action) {
              const Cell here = seen.position;
              expect_cost(planner.search().cost_to_goal(here),
                          weighted_brute_force_cost(planner.belief(), cfg.motion, p.unseen_land,
                                                    here, g, {}, [&](Cell) { return p.unknown; }),
                          "u " + std::to_string(p.unknown) + " seed " + std::to_string(seed) +
                              (blank ? " all unknown" : " outdated"));
            },
            &outcome);
        EXPECT_EQ(outcome, core::Outcome::kGoal) << "u " << p.unknown << " seed " << seed;
      }
    }
  }
  EXPECT_GT(episodes, 60);
  EXPECT_GT(steps, 600);
}

// A cost for unknown cells makes the route prefer water the radar has shown: round a wall
// whose two ends are equally far, the route takes the end the radar has seen open.
TEST(DStarLite, AnUnknownCostMakesTheRoutePreferWaterTheRadarHasShown) {
  // 21 x 21, all unknown but seen water in the south, y = 12..20; start and goal two rows
  // north of it, 20 cells apart.
  const int w = 21, h = 21;
  core::BeliefMap belief;
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h), core::kUnknown);
  for (int y = 12; y < h; ++y)
    for (int x = 0; x < w; ++x) occ[static_cast<std::size_t>(y * w + x)] = core::kFree;
  belief.reset(core::Grid(w, h, 10.0, occ));
  auto first_step_y = [&](double u) {
    planning::DStarLite search;
    planning::RouteCosts costs;
    costs.unknown = u;
    search.reset(belief, {}, {0, 10}, {20, 10}, costs);
    search.compute();
    // The route's lowest row: 10 straight across when unknown is free (20 against about
    // 24 through the seen water), the seen water when unknown is dear (80 against about 36).
    int lowest = 0;
    for (const Cell c : search.route(100)) lowest = std::max(lowest, c.y);
    return lowest;
  };
  EXPECT_EQ(first_step_y(1.0), 10);
  EXPECT_GE(first_step_y(4.0), 12);
}

TEST(DStarLite, RefusesAnUnknownCostBelowOne) {
  core::BeliefMap belief;
  belief.reset(core::Grid(3, 3, 10.0, std::vector<std::int8_t>(9, core::kUnknown)));
  planning::DStarLite search;
  for (const double u : {0.0, 0.5, -1.0, kInf}) {
    planning::RouteCosts costs;
    costs.unknown = u;
    EXPECT_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, costs), std::invalid_argument) << u;
  }
  planning::RouteCosts costs;
  costs.unknown = 2.0;
  EXPECT_NO_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, costs));
}

TEST(DStarLite, RefusesAnUnseenLandCostBelowOne) {
  core::BeliefMap belief;
  belief.reset(core::Grid(3, 3, 10.0, std::vector<std::int8_t>(9, core::kFree)));
  planning::DStarLite search;
  for (const double c : {0.5, -1.0, kInf}) {
    EXPECT_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, planning::RouteCosts{c}),
                 std::invalid_argument)
        << c;
  }
  EXPECT_NO_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, planning::RouteCosts{1.0}));
}

// With the cost of unseen land learned from the scans (unseen_land_prior_cells), each
// class of charted land is repriced as the evidence comes in, and only round the cells
// the search has reached: after every step the cost from the USV is still the brute
// force's with each unseen land cell at its class's current price.
// With landmass_prior_cells each landmass's classes are priced apart, and a landmass the
// radar shows solid may cost more than the prior: still the brute force's at those prices.
// (Those raises on the route are what showed compute()'s stop at the paper's key test to be
// early by a rounding: this test fails with it, see DStarLite::past.)
TEST(DStarLite, WithALearnedUnseenLandCostRepairedCostsMatchBruteForceAtEveryStep) {
  int episodes = 0, steps = 0, repriced = 0, dearer = 0;
  for (const auto& [prior_cells, landmass_cells] :
       std::vector<std::pair<double, double>>{{2.0, 0.0}, {8.0, 0.0}, {8.0, 1.0}, {4.0, 4.0}}) {
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      core::Rng rng(seed + 1700);
      const auto truth = std::make_shared<const core::Grid>(random_grid(rng, 16, 12, 0.25));
      const auto believed = std::make_shared<const core::Grid>(outdated(*truth, rng));
      core::EpisodeConfig cfg;
      cfg.radar.range_m = 15.0;
      cfg.step_limit = 200;
      Cell s, g;
      if (!pick_pair(*truth, cfg.motion, rng, s, g)) continue;
      planning::RouteCosts costs{32.0, prior_cells};
      costs.landmass_prior_cells = landmass_cells;
      planning::DStarLitePlanner planner(costs);
      core::Outcome outcome;
      ++episodes;
      steps += sail(
          planner, truth, believed, cfg, s, g,
          [&](const core::Observation& seen, core::Action) {
            const Cell here = seen.position;
            const auto& memory = planner.memory();
            expect_cost(
                planner.search().cost_to_goal(here),
                weighted_brute_force_cost(planner.belief(), cfg.motion, 32.0, here, g,
                                          [&](Cell x) { return memory.unseen_land_cost(x); }),
                "seed " + std::to_string(seed) + ", prior cells " + std::to_string(prior_cells) +
                    ", landmass prior cells " + std::to_string(landmass_cells));
            for (int x = 0; x < believed->width(); ++x)
              if (believed->value({x, 0}) >= core::kWaterBelow) {
                repriced += memory.unseen_land_cost({x, 0}) < 32;
                dearer += memory.unseen_land_cost({x, 0}) > 32;
              }
          },
          &outcome);
      EXPECT_EQ(outcome, core::Outcome::kGoal) << "seed " << seed;
    }
  }
  EXPECT_GT(episodes, 40);
  EXPECT_GT(steps, 400);
  EXPECT_GT(repriced, 0);  // the charts are 15 % wrong: the prices did fall
  EXPECT_GT(dearer, 0);    // and per landmass, some rose above the prior
}

// The strait of the test above, shut on the chart, at a prior of 32 per cell: the long
// way round is cheaper. Where the radar first shows a phantom island off the start
// (charted land that is water), the route learns that this chart's coastlines are wrong,
// the strait's price falls, and the USV takes it. Where the chart's land proves right,
// the price stays and the route is the fixed cost's.
TEST(DStarLite, ALearnedUnseenLandCostTakesTheStraitOnlyWhereTheChartProvesWrong) {
  const int w = 21, h = 15;
  std::vector<std::int8_t> truth_occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 14; ++y) truth_occ[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  auto right_elsewhere = truth_occ;  // only the strait is wrong
  truth_occ[static_cast<std::size_t>(2 * w + 10)] = core::kFree;
  auto phantom_island = right_elsewhere;
  for (int y = 3; y <= 5; ++y)
    for (int x = 3; x <= 5; ++x)
      phantom_island[static_cast<std::size_t>(y * w + x)] = core::kOccupied;
  const auto truth = std::make_shared<const core::Grid>(w, h, 10.0, truth_occ);
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 25.0;
  cfg.step_limit = 200;
  auto sail = [&](const std::vector<std::int8_t>& chart_occ, planning::RouteCosts costs) {
    planning::DStarLitePlanner planner(costs);
    planner.set_environment(std::make_shared<const core::Grid>(w, h, 10.0, chart_occ), cfg);
    core::Episode ep(truth, cfg);
    ep.reset({2, 2}, {18, 2});
    EXPECT_TRUE(planner.begin_episode({2, 2}, {18, 2}).ok());
    while (!ep.done()) ep.step(planner.next_action(ep.observation()));
    EXPECT_EQ(ep.outcome(), core::Outcome::kGoal);
    return ep.steps();
  };
  const planning::RouteCosts fixed{32.0}, learned{32.0, 8.0};
  EXPECT_EQ(sail(phantom_island, learned), 16);  // straight through the strait
  EXPECT_GE(sail(phantom_island, fixed), 24);    // round the end of the wall
  EXPECT_EQ(sail(right_elsewhere, learned), sail(right_elsewhere, fixed));
  EXPECT_GE(sail(right_elsewhere, learned), 24);
}

// A long wall charted a cell too wide on each side (its edges wrong, its middle real), a
// phantom block by the start (its middle wrong too) and, far off, an island no scan sees.
// Learned per class, the block makes all the chart's middles cheap, the wall's and the far
// island's alike, and the route probes the wall for a way through; learned per landmass
// (landmass_prior_cells), the wall's middle, seen solid, turns dearer than the prior while
// the far island keeps the class's price, and the USV goes round sooner.
TEST(DStarLite, LandmassPricesMakeAWallSeenSolidDearWhereItIsNotSeen) {
  const int w = 30, h = 18;
  auto at = [w](int x, int y) { return static_cast<std::size_t>(y * w + x); };
  std::vector<std::int8_t> truth_occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 15; ++y) truth_occ[at(12, y)] = core::kOccupied;
  auto chart_occ = truth_occ;
  for (int y = 0; y < 15; ++y) chart_occ[at(11, y)] = chart_occ[at(13, y)] = core::kOccupied;
  for (int y = 13; y <= 16; ++y)
    for (int x = 24; x <= 27; ++x)
      chart_occ[at(x, y)] = truth_occ[at(x, y)] = core::kOccupied;  // the far island
  const auto wall_only = std::make_shared<const core::Grid>(w, h, 10.0, chart_occ);
  for (int y = 4; y <= 6; ++y)
    for (int x = 3; x <= 5; ++x) chart_occ[at(x, y)] = core::kOccupied;  // the phantom block
  const auto truth = std::make_shared<const core::Grid>(w, h, 10.0, truth_occ);
  const auto chart = std::make_shared<const core::Grid>(w, h, 10.0, chart_occ);
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 25.0;
  cfg.step_limit = 300;
  struct Result {
    int steps;
    double wall_middle, far_middle;  // at the end, the price of an unseen cell of each (0: none)
  };
  auto run = [&](double landmass_cells, double prior = 32.0,
                 const std::shared_ptr<const core::Grid>& believed = nullptr) {
    planning::RouteCosts costs{prior, 8.0};
    costs.landmass_prior_cells = landmass_cells;
    planning::DStarLitePlanner planner(costs);
    core::Outcome outcome;
    const int steps = sail(
        planner, truth, believed ? believed : chart, cfg, {4, 2}, {20, 2},
        [](const core::Observation&, core::Action) {}, &outcome);
    EXPECT_EQ(outcome, core::Outcome::kGoal) << landmass_cells;
    Result r{steps, 0.0, 0.0};
    for (int y = 0; y < 15; ++y)
      if (!planner.belief().seen({12, y}))
        r.wall_middle = planner.memory().unseen_land_cost({12, y});
    EXPECT_FALSE(planner.belief().seen({25, 14}));
    r.far_middle = planner.memory().unseen_land_cost({25, 14});
    return r;
  };
  const Result per_class = run(0.0), per_landmass = run(1.0);
  EXPECT_LT(per_class.far_middle, 32.0);      // the block's middle was water: middles are cheap
  EXPECT_EQ(per_class.wall_middle, 0.0);      // and the USV probed the whole wall
  EXPECT_GT(per_landmass.wall_middle, 32.0);  // seen solid, the wall is dear where unseen
  EXPECT_EQ(per_landmass.far_middle, per_class.far_middle);  // no scan saw the far island
  EXPECT_LT(per_landmass.steps, per_class.steps);            // 33 against 37
  // Without the block the middles keep a prior above RouteCosts::kMaxLearnedCost, and the
  // wall seen solid keeps it too: never cheaper than a landmass nothing is known of.
  EXPECT_EQ(run(1.0, 4096.0, wall_only).wall_middle, 4096.0);
}

TEST(DStarLite, RefusesALearnedUnseenLandCostWithoutACostOrBelowOneCell) {
  core::BeliefMap belief;
  belief.reset(core::Grid(3, 3, 10.0, std::vector<std::int8_t>(9, core::kFree)));
  planning::DStarLite search;
  EXPECT_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, planning::RouteCosts{0.0, 8.0}),
               std::invalid_argument);  // nothing to learn: the chart is trusted
  for (const double n : {0.5, -1.0, kInf}) {
    EXPECT_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, planning::RouteCosts{32.0, n}),
                 std::invalid_argument)
        << n;
  }
  EXPECT_NO_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, planning::RouteCosts{32.0, 1.0}));
}

// RouteCosts::defer_repricing: the price a scan teaches applies from the next scan on. At
// every step of outdated-chart episodes, the deferred route's prices are the exact route's
// of one scan before (both fed the same scans), its cost from the USV is still the brute
// force's at those prices, and after_action() brings it level with the exact route.
TEST(DStarLite, DeferredRepricingIsExactAtThePricesOfTheScanBefore) {
  int steps = 0, lagging = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto e = outdated_episode(seed + 2300, 16, 12);
    if (!e) continue;
    planning::RouteCosts exact_costs{32.0, 4.0};
    exact_costs.landmass_prior_cells = seed % 2 == 0 ? 2.0 : 0.0;  // per landmass or not
    planning::RouteCosts deferred_costs = exact_costs;
    deferred_costs.defer_repricing = true;
    planning::DStarLitePlanner exact(exact_costs), deferred(deferred_costs);
    exact.set_environment(e->believed, e->cfg);
    ASSERT_TRUE(exact.begin_episode(e->start, e->goal).ok());
    auto prices = [&](const planning::DStarLitePlanner& p) {
      return charted_land_prices(p, *e->believed);
    };
    // The deferred route's cost from `here`, against the brute force at its own prices.
    auto expect_exact_at_its_prices = [&](Cell here, const std::string& where) {
      expect_cost(
          deferred.search().cost_to_goal(here),
          weighted_brute_force_cost(deferred.belief(), e->cfg.motion, 32.0, here, e->goal,
                                    [&](Cell x) { return deferred.memory().unseen_land_cost(x); }),
          where);
    };
    std::vector<double> exact_before = prices(exact);
    steps += sail(deferred, e->truth, e->believed, e->cfg, e->start, e->goal,
                  [&](const core::Observation& seen, core::Action) {
                    const std::string where = "seed " + std::to_string(seed);
                    exact.next_action(seen);  // the same scan
                    ASSERT_EQ(prices(deferred), exact_before) << where << ": a scan late";
                    expect_exact_at_its_prices(seen.position, where);
                    exact_before = prices(exact);
                    if (prices(deferred) != exact_before) ++lagging;
                    deferred.after_action();
                    ASSERT_EQ(prices(deferred), exact_before) << where << ": level again";
                    expect_exact_at_its_prices(seen.position, where + ", after the move");
                  });
  }
  EXPECT_GT(steps, 200);
  EXPECT_GT(lagging, 10);  // the charts are 15 % wrong: prices did fall, a scan late
}

// Planner::after_action() only moves the work: a deferred route whose planner is never
// given it reprices at its next decision instead, and every move, route cost and price is
// the same.
TEST(DStarLite, DeferredRepricingGivesTheSameMovesWithOrWithoutAfterAction) {
  int episodes = 0, repricings = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto e = outdated_episode(seed + 2400, 20, 14);
    if (!e) continue;
    // Per decision: the USV's cell, the route's cost from it and the land's prices.
    auto decisions = [&](bool call_after_action) {
      planning::RouteCosts costs{32.0, 4.0};
      costs.defer_repricing = true;
      planning::DStarLitePlanner planner(costs);
      std::vector<double> out;
      sail(planner, e->truth, e->believed, e->cfg, e->start, e->goal,
           [&](const core::Observation& seen, core::Action) {
             const auto prices = charted_land_prices(planner, *e->believed);
             out.insert(out.end(),
                        {static_cast<double>(seen.position.x), static_cast<double>(seen.position.y),
                         planner.search().cost_to_goal(seen.position)});
             out.insert(out.end(), prices.begin(), prices.end());
             if (!call_after_action) return;
             planner.after_action();
             if (charted_land_prices(planner, *e->believed) != prices) ++repricings;
           });
      return out;
    };
    EXPECT_EQ(decisions(true), decisions(false)) << "seed " << seed;
    ++episodes;
  }
  EXPECT_GT(episodes, 5);
  EXPECT_GT(repricings, 10);  // after_action() did reprice
}

TEST(DStarLite, RefusesDeferredRepricingWithNothingLearned) {
  core::BeliefMap belief;
  belief.reset(core::Grid(3, 3, 10.0, std::vector<std::int8_t>(9, core::kFree)));
  planning::DStarLite search;
  for (const planning::RouteCosts base : {planning::RouteCosts{}, planning::RouteCosts{32.0}}) {
    planning::RouteCosts costs = base;
    costs.defer_repricing = true;
    EXPECT_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, costs), std::invalid_argument);
    EXPECT_THROW(planning::DStarLitePlanner{costs}, std::invalid_argument);
  }
  planning::RouteCosts learned{32.0, 8.0};
  learned.defer_repricing = true;
  EXPECT_NO_THROW(search.reset(belief, {}, {0, 0}, {2, 2}, learned));
}
