#include <gtest/gtest.h>

#include <cmath>

#include "usv/core/motion.hpp"

using namespace usv::core;

namespace {
// Rows given north first, as a picture: '#' land, '.' water.
Grid picture(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h));
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) occ[static_cast<std::size_t>((h - 1 - r) * w + x)] = rows[r][x] == '#' ? 100 : 0;
  }
  return Grid(w, h, 10.0, occ);
}
}  // namespace

TEST(Actions, RunCounterClockwiseFromEast) {
  EXPECT_EQ(apply({5, 5}, Action::kEast), (Cell{6, 5}));
  EXPECT_EQ(apply({5, 5}, Action::kNorthEast), (Cell{6, 6}));
  EXPECT_EQ(apply({5, 5}, Action::kNorth), (Cell{5, 6}));
  EXPECT_EQ(apply({5, 5}, Action::kNorthWest), (Cell{4, 6}));
  EXPECT_EQ(apply({5, 5}, Action::kWest), (Cell{4, 5}));
  EXPECT_EQ(apply({5, 5}, Action::kSouthWest), (Cell{4, 4}));
  EXPECT_EQ(apply({5, 5}, Action::kSouth), (Cell{5, 4}));
  EXPECT_EQ(apply({5, 5}, Action::kSouthEast), (Cell{6, 4}));
  EXPECT_EQ(action_between({1, 1}, {2, 2}), Action::kNorthEast);
  EXPECT_FALSE(action_between({1, 1}, {3, 1}).has_value());
  EXPECT_THROW(action_from_int(8), std::out_of_range);
}

TEST(Motion, ForbidsCuttingACornerBetweenTouchingLand) {
  const Grid g = picture({"#.",
                          ".."});
  // From (0,0) north-east to (1,1): the cell (0,1) beside the diagonal is land.
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kNorthEast, {}).outcome, MoveOutcome::kCollision);
  MotionRules loose;
  loose.allow_corner_cutting = true;
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kNorthEast, loose).outcome, MoveOutcome::kMoved);
}

TEST(Motion, AllowsADiagonalWhenBothSidesAreWater) {
  const Grid g = picture({"..",
                          ".."});
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kNorthEast, {}).outcome, MoveOutcome::kMoved);
}

TEST(Motion, ReportsLandAndTheEdgeDifferently) {
  const Grid g = picture({".#"});
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kEast, {}).outcome, MoveOutcome::kCollision);
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kWest, {}).outcome, MoveOutcome::kOutOfBounds);
  EXPECT_EQ(attempt_move(g, {0, 0}, Action::kWest, {}).target, (Cell{-1, 0}));
}

TEST(Motion, MeasuresDiagonalStepsAsRootTwoResolutions) {
  EXPECT_DOUBLE_EQ(step_length_m(Action::kEast, 102.0), 102.0);
  EXPECT_DOUBLE_EQ(step_length_m(Action::kSouthWest, 102.0), std::sqrt(2.0) * 102.0);
}

TEST(Motion, MasksOnlyMovesThatLeaveTheChart) {
  const Grid g = picture({"...",
                          "..."});
  const auto ok = in_bounds_moves(g, {0, 0});
  EXPECT_TRUE(ok[static_cast<int>(Action::kEast)]);
  EXPECT_TRUE(ok[static_cast<int>(Action::kNorthEast)]);
  EXPECT_FALSE(ok[static_cast<int>(Action::kWest)]);
  EXPECT_FALSE(ok[static_cast<int>(Action::kSouth)]);
  EXPECT_FALSE(ok[static_cast<int>(Action::kSouthEast)]);
}
