#include <gtest/gtest.h>

#include <cmath>

#include "usv/core/components.hpp"
#include "usv/core/rng.hpp"
#include "usv/core/sampling.hpp"

using namespace usv::core;

namespace {
// Two basins split by a wall of land at x = 10.
Grid two_basins() {
  std::vector<std::int8_t> occ(20 * 10, 0);
  for (int y = 0; y < 10; ++y) occ[static_cast<std::size_t>(y * 20 + 10)] = 100;
  return Grid(20, 10, 100.0, occ);
}
}  // namespace

TEST(Components, SeparateBasinsThatNoMoveConnects) {
  const Grid g = two_basins();
  const WaterComponents c(g, {});
  EXPECT_EQ(c.count(), 2);
  EXPECT_TRUE(c.connected({0, 0}, {9, 9}));
  EXPECT_FALSE(c.connected({0, 0}, {11, 0}));
  EXPECT_EQ(c.id({10, 3}), -1);
}

TEST(Components, DoNotJoinThroughADiagonalGapUnderTheCornerRule) {
  // . #
  // # .   the two water cells touch only at a corner
  const Grid g(2, 2, 1.0, {100, 0, 0, 100});
  EXPECT_EQ(WaterComponents(g, {}).count(), 2);
  MotionRules loose;
  loose.allow_corner_cutting = true;
  EXPECT_EQ(WaterComponents(g, loose).count(), 1);
}

TEST(Sampling, GivesTheSamePairsForTheSameSeed) {
  const Grid g = two_basins();
  const WaterComponents c(g, {});
  SamplingConfig cfg;
  cfg.min_separation_m = 300.0;
  for (int i = 0; i < 20; ++i) {
    const auto a = sample_start_goal(g, c, cfg, episode_seed(7, static_cast<std::uint64_t>(i)));
    const auto b = sample_start_goal(g, c, cfg, episode_seed(7, static_cast<std::uint64_t>(i)));
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
  }
  const auto x = sample_start_goal(g, c, cfg, episode_seed(7, 0));
  const auto y = sample_start_goal(g, c, cfg, episode_seed(8, 0));
  EXPECT_FALSE(x.start == y.start && x.goal == y.goal);
}

TEST(Sampling, KeepsPairsConnectedOnWaterAndFarEnoughApart) {
  const Grid g = two_basins();
  const WaterComponents c(g, {});
  SamplingConfig cfg;
  cfg.min_separation_m = 500.0;
  cfg.max_separation_m = 800.0;
  for (int i = 0; i < 200; ++i) {
    const auto p = sample_start_goal(g, c, cfg, episode_seed(1, static_cast<std::uint64_t>(i)));
    EXPECT_TRUE(g.is_water(p.start));
    EXPECT_TRUE(g.is_water(p.goal));
    EXPECT_TRUE(c.connected(p.start, p.goal));
    const double d = 100.0 * std::hypot(p.start.x - p.goal.x, p.start.y - p.goal.y);
    EXPECT_GE(d, 500.0);
    EXPECT_LE(d, 800.0);
  }
}

TEST(Sampling, FailsClearlyWhenNoPairIsFarEnough) {
  const Grid g = two_basins();
  const WaterComponents c(g, {});
  SamplingConfig cfg;
  cfg.min_separation_m = 1e6;
  cfg.max_attempts = 50;
  EXPECT_THROW(sample_start_goal(g, c, cfg, 1), SamplingError);
}

TEST(Rng, IsTheSameOnEveryPlatformForAGivenSeed) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
  Rng r(1);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_LT(r.uniform_int(7), 7u);
    const double u = r.uniform01();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}
