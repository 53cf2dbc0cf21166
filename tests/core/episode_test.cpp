#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "usv/core/episode.hpp"

using namespace usv::core;

namespace {
std::shared_ptr<const Grid> strip(int w) {
  // One row of water with land at x = w - 1.
  // (At least one cell: GCC warns of a write past an empty vector otherwise.)
  std::vector<std::int8_t> occ(static_cast<std::size_t>(std::max(w, 1)), 0);
  occ.back() = 100;
  return std::make_shared<const Grid>(w, 1, 100.0, occ);
}
}  // namespace

TEST(Episode, ReachesTheGoalAndSumsTheReward) {
  Episode e(strip(6), {});
  e.reset({0, 0}, {3, 0});
  for (int i = 0; i < 3; ++i) e.step(Action::kEast);
  EXPECT_EQ(e.outcome(), Outcome::kGoal);
  EXPECT_EQ(e.steps(), 3);
  EXPECT_NEAR(e.episode_return(), 3 * (5 - 0.002) + 100, 1e-12);
  EXPECT_DOUBLE_EQ(e.path_length_m(), 300.0);
  EXPECT_EQ(e.path().size(), 4u);
}

TEST(Episode, StopsOnLandWithoutMovingOntoIt) {
  Episode e(strip(3), {});
  e.reset({0, 0}, {1, 0});
  e.reset({1, 0}, {0, 0});
  const auto r = e.step(Action::kEast);  // (2,0) is land
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_EQ(r.cell, (Cell{1, 0}));
  EXPECT_EQ(e.path().size(), 1u);
  EXPECT_THROW(e.step(Action::kWest), std::logic_error);
}

TEST(Episode, EndsAtTheEdgeAsOutOfBounds) {
  Episode e(strip(4), {});
  e.reset({0, 0}, {2, 0});
  EXPECT_EQ(e.step(Action::kSouth).outcome, Outcome::kOutOfBounds);
}

TEST(Episode, TimesOutAtTheStepLimit) {
  EpisodeConfig cfg;
  cfg.step_limit = 2;
  Episode e(strip(6), cfg);
  e.reset({0, 0}, {4, 0});
  e.step(Action::kEast);
  EXPECT_FALSE(e.done());
  e.step(Action::kWest);
  EXPECT_EQ(e.outcome(), Outcome::kTimeout);
}

TEST(Episode, RejectsStartsAndGoalsOnLandOrOffTheChart) {
  Episode e(strip(4), {});
  EXPECT_THROW(e.reset({3, 0}, {0, 0}), EpisodeSetupError);
  EXPECT_THROW(e.reset({0, 0}, {3, 0}), EpisodeSetupError);
  EXPECT_THROW(e.reset({-1, 0}, {0, 0}), EpisodeSetupError);
  EXPECT_THROW(e.reset({0, 0}, {0, 5}), EpisodeSetupError);
  EXPECT_THROW(e.reset({1, 0}, {1, 0}), EpisodeSetupError);
}

TEST(Episode, ObservesGoalDirectionCounterClockwiseFromEast) {
  auto g = std::make_shared<const Grid>(5, 5, 10.0, std::vector<std::int8_t>(25, 0));
  Episode e(g, {});
  e.reset({2, 2}, {2, 4});
  EXPECT_NEAR(e.observation().goal_direction_rad, std::acos(0.0), 1e-12);
  EXPECT_DOUBLE_EQ(e.observation().goal_distance_cells, 2.0);
}

TEST(Episode, MasksMovesOffTheChartUnderTheMaskPolicy) {
  EpisodeConfig cfg;
  cfg.edge_policy = EdgePolicy::kMask;
  Episode e(strip(5), cfg);
  e.reset({0, 0}, {2, 0});
  EXPECT_TRUE(e.observation().allowed[0]);
  EXPECT_FALSE(e.observation().allowed[2]);
}
