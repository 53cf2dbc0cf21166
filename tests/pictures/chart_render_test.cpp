// Chart pictures: paths in their outcome's colour, margins for the edge ticks of a geo chart.
#include "usv/pictures/chart_render.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"

using namespace usv;

namespace {

core::Grid open_water(int w, int h) {
  return core::Grid(w, h, 100.0, std::vector<std::int8_t>(static_cast<std::size_t>(w * h), core::kFree));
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

TEST(RenderChartPng, AnUnwritablePathIsAnErrorNamingIt) {
  const auto grid = open_water(4, 4);
  try {
    pictures::render_chart_png(grid, {}, "/proc/usv_no/c.png");
    FAIL() << "wrote into /proc";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/usv_no/c.png"), std::string::npos) << e.what();
  }
}
