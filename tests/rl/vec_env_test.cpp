#include "usv/rl/vec_env.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "usv/core/motion.hpp"
#include "usv/planning/grid_search.hpp"

namespace usv::rl {
namespace {

std::shared_ptr<const core::Grid> open_grid() {
  return std::make_shared<const core::Grid>(6, 6, 100.0, std::vector<std::int8_t>(36, core::kFree));
}

scenario::StartGoalConfig fixed_pair(core::Cell s, core::Cell g) {
  scenario::StartGoalConfig c;
  c.mode = scenario::StartGoalMode::kFixed;
  c.pairs = {{s, g}};
  return c;
}

TEST(VecEnv, ResetsAnEnvWhoseEpisodeEndedAndReportsIt) {
  const auto grid = open_grid();
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 100;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, cfg);
  VecEnv envs(grid, cfg, fixed_pair({1, 1}, {2, 1}), spec, 2, 7);
  const nn::Matrix first = envs.observations();
  envs.step({0, 4});  // env 0 reaches the goal; env 1 moves away
  EXPECT_EQ(envs.dones()[0], 1.0f);
  EXPECT_EQ(envs.dones()[1], 0.0f);
  EXPECT_FLOAT_EQ(envs.rewards()[0], 5.0f - 0.002f + 100.0f);  // closer, idle, goal
  ASSERT_EQ(envs.finished().size(), 1u);
  EXPECT_EQ(envs.finished()[0].env, 0);
  EXPECT_EQ(envs.finished()[0].outcome, core::Outcome::kGoal);
  EXPECT_EQ(envs.finished()[0].length, 1);
  EXPECT_EQ(envs.env(0).position(), (core::Cell{1, 1}));  // a new episode at the start
  EXPECT_TRUE(envs.observations().col(0).isApprox(first.col(0)));
  EXPECT_FALSE(envs.observations().col(1).isApprox(first.col(1)));
  EXPECT_EQ(envs.total_steps(), 2);
}

TEST(VecEnv, GivesEachEnvItsOwnRandomStartsAndRepeatsThemForTheSameSeed) {
  const auto grid = open_grid();
  core::EpisodeConfig cfg;
  scenario::StartGoalConfig random;
  random.sampling.min_separation_m = 200;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, cfg);
  VecEnv a(grid, cfg, random, spec, 3, 11), b(grid, cfg, random, spec, 3, 11),
      c(grid, cfg, random, spec, 3, 12);
  EXPECT_TRUE(a.observations().isApprox(b.observations()));
  EXPECT_FALSE(a.observations().isApprox(c.observations()));
  EXPECT_FALSE(a.observations().col(0).isApprox(a.observations().col(1)) &&
               a.observations().col(1).isApprox(a.observations().col(2)));
}

TEST(VecEnv, RejectsAFixedStartOnLand) {
  std::vector<std::int8_t> occ(36, core::kFree);
  occ[1 * 6 + 1] = core::kOccupied;
  const auto grid = std::make_shared<const core::Grid>(6, 6, 100.0, occ);
  core::EpisodeConfig cfg;
  const auto spec = make_observation_spec(ObservationMode::kPaper, true, *grid, cfg);
  try {
    VecEnv envs(grid, cfg, fixed_pair({1, 1}, {4, 4}), spec, 1, 1);
    FAIL() << "no error";
  } catch (const core::EpisodeSetupError& e) {
    EXPECT_NE(std::string(e.what()).find("on land"), std::string::npos) << e.what();
  }
}

TEST(VecEnv, DealsEpisodesToChartsInTurnSoEveryEnvSeesEveryChart) {
  // Two open charts of different sizes: an episode's start tells them apart.
  const auto small = open_grid();
  const auto large = std::make_shared<const core::Grid>(
      12, 12, 100.0, std::vector<std::int8_t>(144, core::kFree));
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 100;
  scenario::StartGoalConfig random;
  random.sampling.min_separation_m = 200;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *small, cfg);
  VecEnv envs({{"small", small}, {"large", large}}, cfg, random, spec, 2, 5);
  EXPECT_EQ(envs.charts(), 2);
  EXPECT_EQ(envs.chart_of(0), 0);
  EXPECT_EQ(envs.chart_of(1), 1);
  EXPECT_EQ(&envs.env(0).grid(), small.get());
  EXPECT_EQ(&envs.env(1).grid(), large.get());
  // Run until each env has finished a few episodes; their charts alternate.
  std::vector<std::vector<int>> charts_seen(2);
  for (int step = 0; step < 4000 && (charts_seen[0].size() < 4 || charts_seen[1].size() < 4); ++step) {
    envs.step({step % 8, (step * 3) % 8});
    for (const auto& e : envs.finished()) charts_seen[static_cast<std::size_t>(e.env)].push_back(e.chart);
    envs.finished().clear();
  }
  ASSERT_GE(charts_seen[0].size(), 4u);
  ASSERT_GE(charts_seen[1].size(), 4u);
  EXPECT_EQ((std::vector<int>(charts_seen[0].begin(), charts_seen[0].begin() + 4)),
            (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ((std::vector<int>(charts_seen[1].begin(), charts_seen[1].begin() + 4)),
            (std::vector<int>{1, 0, 1, 0}));
}

TEST(VecEnv, KeepsTheSingleChartStreamsWhenMoreChartsAreAdded) {
  // The first chart's start/goal stream does not depend on the other charts, so a
  // one-chart run's episodes stay what they were.
  const auto grid = open_grid();
  core::EpisodeConfig cfg;
  scenario::StartGoalConfig random;
  random.sampling.min_separation_m = 200;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, cfg);
  VecEnv one(grid, cfg, random, spec, 1, 3);
  VecEnv two({{"a", grid}, {"b", open_grid()}}, cfg, random, spec, 1, 3);
  EXPECT_EQ(one.env(0).start(), two.env(0).start());
  EXPECT_EQ(one.env(0).goal(), two.env(0).goal());
}

TEST(VecEnv, NamesAChartWhoseRadarImageHasAnotherSize) {
  const auto fine = open_grid();  // 100 m cells: 100 m radar -> 3x3
  const auto coarse = std::make_shared<const core::Grid>(6, 6, 250.0, std::vector<std::int8_t>(36, core::kFree));
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 100;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *fine, cfg);
  try {
    VecEnv envs({{"fine.yaml", fine}, {"coarse.yaml", coarse}}, cfg, {}, spec, 1, 1);
    FAIL() << "no error";
  } catch (const ObservationSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("chart coarse.yaml: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("half size 0"), std::string::npos) << e.what();
  }
}

TEST(VecEnv, NamesTheChartOnWhichAFixedStartIsLand) {
  std::vector<std::int8_t> occ(36, core::kFree);
  occ[1 * 6 + 1] = core::kOccupied;
  const auto land = std::make_shared<const core::Grid>(6, 6, 100.0, occ);
  core::EpisodeConfig cfg;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *land, cfg);
  try {
    VecEnv envs({{"open.yaml", open_grid()}, {"island.yaml", land}}, cfg, fixed_pair({1, 1}, {4, 4}),
                spec, 1, 1);
    FAIL() << "no error";
  } catch (const core::EpisodeSetupError& e) {
    EXPECT_NE(std::string(e.what()).find("chart island.yaml: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("on land"), std::string::npos) << e.what();
  }
}

TEST(VecEnv, TheOracleMovesAlongAShortestRouteOnTheTrueChartRoundAWall) {
  // A wall from the top to row 4 at x = 3: from (1, 1) to (5, 1) the shortest route goes
  // down round its foot; the oracle's every move must shorten the true distance by the
  // move's own length, and its moves must reach the goal in the optimum's number of moves.
  std::vector<std::int8_t> occ(36, core::kFree);
  for (int y = 0; y <= 4; ++y) occ[static_cast<std::size_t>(y * 6 + 3)] = core::kOccupied;
  const auto grid = std::make_shared<const core::Grid>(6, 6, 100.0, occ);
  core::EpisodeConfig cfg;
  cfg.radar.range_m = 100;
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, cfg);
  VecEnv envs(grid, cfg, fixed_pair({1, 1}, {5, 1}), spec, 1, 3);
  EXPECT_THROW(envs.oracle_moves(0), std::logic_error);
  envs.enable_oracle();
  const auto field = planning::distance_field_cells(*grid, cfg.motion, {5, 1});
  int moves = 0;
  while (envs.dones()[0] == 0.0f || moves == 0) {
    const core::Cell at = envs.env(0).position();
    const std::uint8_t set = envs.oracle_moves(0);
    ASSERT_NE(set, 0) << "no oracle move at (" << at.x << ", " << at.y << ")";
    for (int m = 0; m < core::kActionCount; ++m) {  // exactly the moves on a shortest route
      const auto move = core::action_from_int(m);
      const bool shortest =
          core::can_move(*grid, at, move, cfg.motion) &&
          std::abs(field[static_cast<std::size_t>(grid->index(at))] -
                   field[static_cast<std::size_t>(grid->index(core::apply(at, move)))] -
                   (core::is_diagonal(move) ? std::sqrt(2.0) : 1.0)) < 1e-9;
      EXPECT_EQ((set >> m) & 1u, shortest ? 1u : 0u)
          << "move " << m << " at (" << at.x << ", " << at.y << ")";
    }
    int a = 0;
    while (!(set & (1u << a))) ++a;  // the lowest of the oracle's equal moves
    const core::Cell next = core::apply(at, core::action_from_int(a));
    const double length = core::is_diagonal(core::action_from_int(a)) ? std::sqrt(2.0) : 1.0;
    EXPECT_NEAR(field[static_cast<std::size_t>(grid->index(at))] -
                    field[static_cast<std::size_t>(grid->index(next))],
                length, 1e-9)
        << "move " << moves << " from (" << at.x << ", " << at.y << ")";
    envs.step({a});
    ASSERT_LT(++moves, 20) << "the oracle did not reach the goal";
  }
  EXPECT_EQ(envs.finished().back().outcome, core::Outcome::kGoal);
  // Down to (2, 5) in 4 moves, through the gap at (3, 5) in 2 (the corner rule forbids
  // the diagonals past the wall's foot), up to the goal in 4.
  EXPECT_EQ(moves, 10);
}

}  // namespace
}  // namespace usv::rl
