#include <gtest/gtest.h>

#include "usv/core/reward.hpp"

using namespace usv::core;

// The paper: r1 = +5 closer / -7 otherwise; r2 = -5 on collision / -0.002 otherwise;
// r3 = +100 at the goal, -5 on collision or out of bounds.
TEST(Reward, PaysFivePlusIdleForAStepCloser) {
  EXPECT_DOUBLE_EQ(step_reward({}, 3.0, 2.0, Outcome::kRunning), 5.0 - 0.002);
}

TEST(Reward, ChargesSevenPlusIdleForAStepNotCloser) {
  EXPECT_DOUBLE_EQ(step_reward({}, 3.0, 3.0, Outcome::kRunning), -7.0 - 0.002);
  EXPECT_DOUBLE_EQ(step_reward({}, 3.0, 4.0, Outcome::kRunning), -7.0 - 0.002);
}

TEST(Reward, AddsTheGoalBonusOnArrival) {
  EXPECT_DOUBLE_EQ(step_reward({}, 1.0, 0.0, Outcome::kGoal), 5.0 - 0.002 + 100.0);
}

TEST(Reward, ChargesBothCollisionTermsOnCollision) {
  EXPECT_DOUBLE_EQ(step_reward({}, 2.0, 1.0, Outcome::kCollision), 5.0 - 5.0 - 5.0);
  EXPECT_DOUBLE_EQ(step_reward({}, 2.0, 3.0, Outcome::kCollision), -7.0 - 5.0 - 5.0);
}

TEST(Reward, ChargesTheTerminalPenaltyForLeavingTheChart) {
  EXPECT_DOUBLE_EQ(step_reward({}, 2.0, 3.0, Outcome::kOutOfBounds), -7.0 - 0.002 - 5.0);
}

TEST(Reward, UsesEveryConstantFromTheConfig) {
  RewardConfig c;
  c.closer = 1;
  c.not_closer = -2;
  c.collision = -3;
  c.idle = -0.5;
  c.goal = 10;
  c.terminal_penalty = -4;
  EXPECT_DOUBLE_EQ(step_reward(c, 2, 1, Outcome::kGoal), 1 - 0.5 + 10);
  EXPECT_DOUBLE_EQ(step_reward(c, 2, 3, Outcome::kCollision), -2 - 3 - 4);
}
