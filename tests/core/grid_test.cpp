#include <gtest/gtest.h>

#include "usv/core/grid.hpp"

using usv::core::Cell;
using usv::core::Grid;

TEST(Grid, IndexesRowsFromTheSouthLikeAnOccupancyGrid) {
  std::vector<std::int8_t> occ(3 * 2, 0);
  occ[1 * 3 + 2] = 100;  // x = 2, y = 1: the north-east cell
  const Grid g(3, 2, 10.0, occ);
  EXPECT_EQ(g.index({2, 1}), 5);
  EXPECT_FALSE(g.is_water({2, 1}));
  EXPECT_TRUE(g.is_water({2, 0}));
  EXPECT_EQ(g.cell_at(5), (Cell{2, 1}));
}

TEST(Grid, PlacesCellCentresHalfACellFromTheOrigin) {
  const Grid g(4, 4, 102.0, std::vector<std::int8_t>(16, 0), -50.0, 20.0);
  EXPECT_DOUBLE_EQ(g.centre_x({0, 0}), -50.0 + 51.0);
  EXPECT_DOUBLE_EQ(g.centre_y({1, 2}), 20.0 + 2.5 * 102.0);
}

TEST(Grid, TreatsOffChartAndUnknownCellsAsNotWater) {
  std::vector<std::int8_t> occ = {0, -1, 49, 50};
  const Grid g(2, 2, 1.0, occ);
  EXPECT_TRUE(g.is_water({0, 0}));
  EXPECT_FALSE(g.is_water({1, 0}));   // unknown
  EXPECT_TRUE(g.is_water({0, 1}));    // 49: nearer free than occupied
  EXPECT_FALSE(g.is_water({1, 1}));   // 50
  EXPECT_FALSE(g.is_water({-1, 0}));
  EXPECT_FALSE(g.is_water({0, 2}));
  EXPECT_EQ(g.water_cell_count(), 2);
}

TEST(Grid, RejectsSizesThatDoNotMatchTheData) {
  EXPECT_THROW(Grid(2, 2, 1.0, std::vector<std::int8_t>(3, 0)), std::invalid_argument);
  EXPECT_THROW(Grid(0, 2, 1.0, {}), std::invalid_argument);
  EXPECT_THROW(Grid(1, 1, 0.0, {0}), std::invalid_argument);
}
