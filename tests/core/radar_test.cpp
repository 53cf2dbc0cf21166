#include "usv/core/radar.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace usv::core;

namespace {
Grid open_grid(int w, int h) {
  return Grid(w, h, 102.0, std::vector<std::int8_t>(static_cast<std::size_t>(w * h), 0));
}
}  // namespace

TEST(Radar, SeesTheThreeByThreeNeighbourhoodAtThePapersRange) {
  const RadarConfig cfg;  // 153 m on 102 m cells: 1.5 cells, corners at 1.41 are in range
  EXPECT_EQ(radar_half_size(cfg, 102.0), 1);
  const auto img = radar_scan(open_grid(5, 5), {2, 2}, cfg);
  ASSERT_EQ(img.side(), 3);
  for (auto v : img.cells) EXPECT_EQ(v, kFree);
}

TEST(Radar, MarksCornersBeyondTheRadiusAsUnknown) {
  RadarConfig cfg;
  cfg.range_m = 2.0 * 102.0;  // half size 2; corner (2,2) is at 2.83 cells
  const auto img = radar_scan(open_grid(9, 9), {4, 4}, cfg);
  ASSERT_EQ(img.half_size, 2);
  EXPECT_EQ(img.at(2, 2), kUnknown);
  EXPECT_EQ(img.at(2, 0), kFree);
  EXPECT_EQ(img.at(1, 1), kFree);
}

TEST(Radar, ShowsTheChartEdgeAsObstacleAtTheSouthWestCorner) {
  const RadarConfig cfg;
  const auto img = radar_scan(open_grid(4, 4), {0, 0}, cfg);
  EXPECT_EQ(img.at(-1, 0), kOccupied);
  EXPECT_EQ(img.at(0, -1), kOccupied);
  EXPECT_EQ(img.at(-1, -1), kOccupied);
  EXPECT_EQ(img.at(1, 1), kFree);
  EXPECT_EQ(img.at(0, 0), kFree);
}

TEST(Radar, CanLeaveTheEdgeUnknownInstead) {
  RadarConfig cfg;
  cfg.off_chart_as_obstacle = false;
  const auto img = radar_scan(open_grid(4, 4), {3, 3}, cfg);
  EXPECT_EQ(img.at(1, 0), kUnknown);
  EXPECT_EQ(img.at(0, 1), kUnknown);
}

TEST(Radar, PutsNorthernCellsInHigherRows) {
  std::vector<std::int8_t> occ(9, 0);
  occ[2 * 3 + 1] = 100;  // (1, 2): north of the centre
  const auto img = radar_scan(Grid(3, 3, 102.0, occ), {1, 1}, RadarConfig{});
  EXPECT_EQ(img.at(0, 1), kOccupied);
  EXPECT_EQ(img.cells[2 * 3 + 1], kOccupied);
  EXPECT_EQ(img.at(0, -1), kFree);
}

TEST(Radar, SeesOnlyItsOwnCellAtZeroRange) {
  RadarConfig cfg;
  cfg.range_m = 0.0;
  const auto img = radar_scan(open_grid(3, 3), {1, 1}, cfg);
  EXPECT_EQ(img.side(), 1);
}

TEST(Radar, CoverageWarningIsEmptyWhenEveryMoveIsSeen) {
  RadarConfig cfg;  // the paper's 153 m on its 102 m cells: 1.5 cells, past the diagonal
  EXPECT_EQ(radar_coverage_warning(cfg, 102.0), "");
  cfg.range_m = 500.0;
  EXPECT_EQ(radar_coverage_warning(cfg, 250.0), "");
}

TEST(Radar, CoverageWarningNamesTheRangeTheCellsAndWhatWouldCover) {
  RadarConfig cfg;
  cfg.range_m = 500.0;
  const auto diagonal = radar_coverage_warning(cfg, 500.0);
  EXPECT_NE(diagonal.find("range_m 500"), std::string::npos) << diagonal;
  EXPECT_NE(diagonal.find("cells of 500 m"), std::string::npos) << diagonal;
  EXPECT_NE(diagonal.find("diagonal neighbours"), std::string::npos) << diagonal;
  EXPECT_NE(diagonal.find("708 m"), std::string::npos) << diagonal;
  // Shorter than a cell: no neighbour at all is seen.
  EXPECT_NE(radar_coverage_warning(cfg, 600.0).find("any neighbour"), std::string::npos);
  // A radius of exactly the diagonal is enough (the radar's own rounding).
  cfg.range_m = 250.0 * std::sqrt(2.0);
  EXPECT_EQ(radar_coverage_warning(cfg, 250.0), "");
}

// range_m 1e9 on 102 m cells asked one scan for ~4e14 cells (std::bad_alloc, naming nothing);
// 153 m on cells of 1e-300 m was a window past int (an undefined cast).
TEST(Radar, AWindowWiderThanTheLargestChartIsRefusedNamingTheRange) {
  RadarConfig cfg;
  cfg.range_m = 4096 * 102.0;
  EXPECT_EQ(radar_window_problem(cfg, 102.0), "");
  EXPECT_EQ(radar_half_size(cfg, 102.0), kMaxRadarHalfCells);
  cfg.range_m = 1e9;
  EXPECT_EQ(radar_window_problem(cfg, 102.0),
            "1e+09 m is 9.80392e+06 cells of 102 m; a radar sees at most 4096 cells each way");
  try {
    (void)radar_scan(open_grid(3, 3), {1, 1}, cfg);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("radar.range_m: 1e+09 m is", 0), 0u) << e.what();
  }
  cfg.range_m = 153.0;
  EXPECT_NE(radar_window_problem(cfg, 1e-300), "");
}
