// Chart pictures: paths in their outcome's colour, margins for the edge ticks of a geo chart.
#include "usv/pictures/chart_render.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "usv/chart_io/chart_info.hpp"
#include "usv/geo/geo_reference.hpp"

#include "support/temp_dir.hpp"

using namespace usv;

namespace {

core::Grid open_water(int w, int h, double resolution_m = 100.0) {
  return core::Grid(w, h, resolution_m, std::vector<std::int8_t>(static_cast<std::size_t>(w * h), core::kFree));
}

}  // namespace

TEST(RenderChartPng, DrawsAPathInItsOutcomesColour) {
  usv::testing::TempDir dir;
  const auto grid = open_water(40, 30);
  std::vector<pictures::DrawnPath> paths = {
      {{{2, 20}, {3, 20}, {4, 20}, {5, 20}, {6, 20}, {7, 20}}, false, {20, 20}, "0", "collision"}};
  pictures::RenderOptions options;
  options.pixels_per_cell = 6;
  const auto out = dir.path() / "c.png";
  pictures::render_chart_png(grid, paths, out, options);
  const cv::Mat img = cv::imread(out.string());
  ASSERT_EQ(img.cols, 40 * 6);
  ASSERT_EQ(img.rows, 30 * 6);
  // The middle of cell (4, 20): row (30 - 1 - 20) * 6 + 3, column 4 * 6 + 3; collision red (BGR).
  const auto px = img.at<cv::Vec3b>((30 - 1 - 20) * 6 + 3, 4 * 6 + 3);
  EXPECT_GT(px[2], 180) << px;
  EXPECT_LT(px[1], 90) << px;
}

TEST(RenderChartPng, LeavesMarginsForTheTicksOfAGeoChart) {
  usv::testing::TempDir dir;
  const auto grid = open_water(40, 30);
  pictures::RenderOptions options;
  options.pixels_per_cell = 4;
  options.title = "t";
  options.geo = chart_io::GeoBounds{"EPSG:4326", 21.6, 21.7, 60.0, 60.05, 40, 30};
  const auto out = dir.path() / "g.png";
  pictures::render_chart_png(grid, {}, out, options);
  const cv::Mat img = cv::imread(out.string());
  EXPECT_GT(img.cols, 40 * 4 + 50);
  EXPECT_GT(img.rows, 30 * 4 + 24 + 20);
}

// On a UTM chart the ticks still name degrees, and each stands where its meridian or parallel
// crosses the chart's edge: the easting/northing under a tick, projected back by PROJ, is a
// round longitude (latitude) to within a pixel. zhoushan.yaml: zone 51N (EPSG:32651), western
// edge at easting 413,610 m, southern edge at northing 3,298,782 m, 172 x 84 cells of 102 m.
TEST(RenderChartPng, PutsDegreeTicksWhereTheMeridiansAndParallelsCrossTheEdgesOfAUtmChart) {
  usv::testing::TempDir dir;
  const std::string yaml = std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml";
  const auto geo = chart_io::load_geo_bounds(yaml, 172, 84);
  ASSERT_TRUE(geo && geo->utm());
  const int ppc = 4, left = 78, w = 172, h = 84;
  const auto grid = open_water(w, h, 102.0);
  pictures::RenderOptions options;
  options.pixels_per_cell = ppc;
  options.geo = geo;
  const auto out = dir.path() / "utm.png";
  pictures::render_chart_png(grid, {}, out, options);
  const cv::Mat img = cv::imread(out.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(img.empty());
  const double metres_per_px = 102.0 / ppc;

  // Bottom margin, 3 px below the chart: only the tick marks are there.
  std::vector<double> east, north;
  for (int x = left; x <= left + w * ppc; ++x) {
    if (img.at<std::uint8_t>(h * ppc + 3, x) < 100) {
      east.push_back(413610.0 + (x - left) * metres_per_px);
      north.push_back(3298782.0);
    }
  }
  ASSERT_EQ(east.size(), 3u) << "ticks at 122.15, 122.20 and 122.25 E";
  geo::UtmProjection(32651).to_lon_lat(east, north);
  const double degree_per_px_east = metres_per_px / (111320.0 * std::cos(29.82 * M_PI / 180.0));
  for (std::size_t i = 0; i < east.size(); ++i) {
    EXPECT_NEAR(east[i], 122.15 + 0.05 * i, 1.5 * degree_per_px_east) << "tick " << i;
  }

  // Left margin, 3 px left of the chart.
  std::vector<double> x_left, y_left;
  for (int y = h * ppc; y >= 0; --y) {
    if (img.at<std::uint8_t>(y, left - 3) < 100) {
      x_left.push_back(413610.0);
      y_left.push_back(3298782.0 + (h * ppc - y) * metres_per_px);
    }
  }
  ASSERT_EQ(x_left.size(), 4u) << "ticks at 29.82, 29.84, 29.86 and 29.88 N";
  geo::UtmProjection(32651).to_lon_lat(x_left, y_left);
  for (std::size_t i = 0; i < y_left.size(); ++i) {
    EXPECT_NEAR(y_left[i], 29.82 + 0.02 * i, 1.5 * metres_per_px / 110850.0) << "tick " << i;
  }
}

TEST(RenderChartPng, AnUnwritablePathIsAnErrorNamingIt) {
  const auto grid = open_water(4, 4);
  try {
    pictures::render_chart_png(grid, {}, "/proc/usv_no/c.png");
    FAIL() << "wrote into /proc";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/usv_no/c.png"), std::string::npos) << e.what();
  }
}

// --pixels-per-cell 1000 on Zhoushan asked OpenCV for 43 GB, and 6 pixels a cell on a chart of
// 4096 cells a side would be 604 million pixels: a picture stays within kMaxPicturePixels.
TEST(RenderChartPng, APictureStaysWithinItsPixelBudget) {
  EXPECT_EQ(pictures::fitting_pixels_per_cell(172, 84, 6), 6);
  EXPECT_EQ(pictures::fitting_pixels_per_cell(2000, 2000, 6), 5);  // 10000 x 10000 = the budget
  EXPECT_EQ(pictures::fitting_pixels_per_cell(8192, 8192, 6), 1);
  EXPECT_EQ(pictures::fitting_pixels_per_cell(100, 100, 6, 100), 1);  // never below 1
  EXPECT_EQ(pictures::picture_size_problem(172, 84, 83), "");
  EXPECT_EQ(
      pictures::picture_size_problem(172, 84, 1000),
      "1000 pixels a cell draws the 172 x 84 cells in 172000 x 84000 pixels; a picture has at most "
      "100000000: 83 a cell at most");
  const auto grid = open_water(4, 4);
  pictures::RenderOptions options;
  options.pixels_per_cell = 6000;
  usv::testing::TempDir dir;
  try {
    pictures::render_chart_png(grid, {}, dir.path() / "c.png", options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("pixels per cell: 6000 pixels a cell draws the 4 x 4 cells"),
        std::string::npos)
        << e.what();
  }
  // 0, the default: 6 a cell where it fits.
  pictures::render_chart_png(grid, {}, dir.path() / "d.png");
  EXPECT_EQ(cv::imread((dir.path() / "d.png").string()).cols, 4 * 6);
}
