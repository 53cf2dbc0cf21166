#include "usv/rl/vec_env.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace usv::rl
