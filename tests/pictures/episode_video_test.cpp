// Episode videos: an MP4 that OpenCV (and ffprobe, where installed) reads back with a frame
// per step plus the held end, at the size the layout promises; frames and chart pictures
// whose markers differ in colour.
#include "usv/pictures/episode_video.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "support/temp_dir.hpp"
#include "usv/pictures/chart_render.hpp"

using namespace usv;

namespace {

core::Grid open_water(int w, int h) {
  return core::Grid(w, h, 100.0,
                    std::vector<std::int8_t>(static_cast<std::size_t>(w * h), core::kFree));
}

// Pixel at the centre of cell `c` in a picture of a `height`-row grid at `ppc`, `top` rows down.
cv::Vec3b at_cell(const cv::Mat& img, core::Cell c, int height, int ppc, int top = 0,
                  int left = 0) {
  return img.at<cv::Vec3b>(top + (height - 1 - c.y) * ppc + ppc / 2, left + c.x * ppc + ppc / 2);
}

bool near(const cv::Vec3b& px, int b, int g, int r) {
  return std::abs(px[0] - b) < 30 && std::abs(px[1] - g) < 30 && std::abs(px[2] - r) < 30;
}

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

}  // namespace

TEST(EpisodeVideo, WritesAnMp4WithAFramePerStepAndTheHeldEndThatOpenCvAndFfprobeRead) {
  usv::testing::TempDir dir;
  const auto grid = open_water(40, 30);
  core::BeliefMap belief;
  belief.reset(grid);
  pictures::VideoOptions options;
  options.pixels_per_cell = 5;
  options.hold_frames = 3;
  options.radar_range_m = 150;
  options.belief_panel = true;
  const auto out = dir.path() / "v.mp4";
  pictures::EpisodeVideo video(grid, out, options);
  EXPECT_EQ(video.width(), 2 * 40 * 5 + 8);
  EXPECT_EQ(video.height(), 30 + 30 * 5);
  pictures::EpisodeFrame f;
  f.start = {2, 2};
  f.goal = {8, 2};
  f.belief = &belief;
  for (int k = 0; k <= 6; ++k) {
    f.step = k;
    f.usv = {2 + k, 2};
    f.trail.push_back(f.usv);
    if (k == 6) f.outcome = "goal";
    video.add(f);
  }
  video.close();
  EXPECT_EQ(video.frames(), 6 + 1 + 3);

  cv::VideoCapture cap(out.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened()) << out;
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), video.width());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), video.height());
  int frames = 0;
  for (cv::Mat m; cap.read(m);) ++frames;
  EXPECT_EQ(frames, 10);

  if (run("command -v ffprobe").empty())
    GTEST_SKIP() << "ffprobe not installed (tools/install_deps.sh installs ffmpeg)";
  const std::string probe =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=width,height,nb_read_frames -of csv=p=0 '" +
          out.string() + "'");
  EXPECT_EQ(probe, "408,180,10\n");
}

TEST(EpisodeVideo, RefusesAFileItCannotWriteNamingIt) {
  const auto grid = open_water(10, 10);
  try {
    pictures::EpisodeVideo video(grid, "/proc/no_such_dir/v.mp4", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/no_such_dir/v.mp4"), std::string::npos) << e.what();
  }
}

TEST(EpisodeFramePng, ShowsTheUsvTheRouteAndTheBeliefWithUnscannedCellsFaded) {
  usv::testing::TempDir dir;
  const auto grid = open_water(30, 20);
  core::BeliefMap belief;
  belief.reset(grid);
  core::RadarConfig radar;
  radar.range_m = 350;  // 3 cells of 100 m: reaches past the USV's disc
  belief.observe(core::radar_scan(grid, {12, 12}, radar), {12, 12});
  pictures::EpisodeFrame f;
  f.start = {10, 12};
  f.goal = {25, 12};
  f.usv = {12, 12};
  f.trail = {{10, 12}, {11, 12}, {12, 12}};
  f.belief = &belief;
  f.route = {{12, 12}, {13, 13}, {14, 14}, {15, 14}};
  pictures::VideoOptions options;
  options.pixels_per_cell = 6;
  options.belief_panel = true;
  const auto out = dir.path() / "f.png";
  pictures::write_episode_frame_png(grid, f, options, out);
  const cv::Mat img = cv::imread(out.string());
  ASSERT_EQ(img.cols, 2 * 30 * 6 + 8);
  ASSERT_EQ(img.rows, 30 + 20 * 6);
  const int right = 30 * 6 + 8;
  // The USV (dark blue) on both panels; the route (magenta) at (14, 14) on both.
  EXPECT_TRUE(near(at_cell(img, {12, 12}, 20, 6, 30), 120, 40, 10))
      << at_cell(img, {12, 12}, 20, 6, 30);
  EXPECT_TRUE(near(at_cell(img, {12, 12}, 20, 6, 30, right), 120, 40, 10));
  EXPECT_TRUE(near(at_cell(img, {14, 14}, 20, 6, 30), 200, 60, 200))
      << at_cell(img, {14, 14}, 20, 6, 30);
  EXPECT_TRUE(near(at_cell(img, {14, 14}, 20, 6, 30, right), 200, 60, 200));
  // A scanned water cell keeps the water colour; one no scan has shown is faded towards grey.
  EXPECT_TRUE(near(at_cell(img, {12, 9}, 20, 6, 30, right), 250, 240, 225))
      << at_cell(img, {12, 9}, 20, 6, 30, right);
  const auto far = at_cell(img, {25, 5}, 20, 6, 30, right);
  EXPECT_TRUE(near(far, 227, 222, 214)) << far;
  EXPECT_LT(far[0], 240) << far;
}

TEST(RenderChartPng, DrawsStartGoalAndEveryEndInAShapeAndColourOfItsOwn) {
  usv::testing::TempDir dir;
  const auto grid = open_water(60, 40);
  std::vector<pictures::DrawnPath> paths = {
      {{{2, 30}, {3, 30}, {4, 30}, {5, 30}}, true, {5, 30}, "0", "goal"},
      {{{2, 20}, {3, 20}, {4, 20}}, false, {30, 20}, "1", "collision"},
      {{{2, 10}, {3, 10}, {4, 10}}, false, {30, 10}, "2", "timeout"}};
  pictures::RenderOptions options;
  options.pixels_per_cell = 8;
  const auto out = dir.path() / "m.png";
  pictures::render_chart_png(grid, paths, out, options);
  const cv::Mat img = cv::imread(out.string());
  ASSERT_EQ(img.rows, 40 * 8);
  const auto start = at_cell(img, {2, 20}, 40, 8), goal = at_cell(img, {30, 20}, 40, 8),
             collision = at_cell(img, {4, 20}, 40, 8), timeout = at_cell(img, {4, 10}, 40, 8),
             reached = at_cell(img, {5, 30}, 40, 8);
  EXPECT_TRUE(near(start, 40, 170, 40)) << "start " << start;              // green
  EXPECT_TRUE(near(goal, 0, 190, 255)) << "goal " << goal;                 // gold
  EXPECT_TRUE(near(reached, 0, 190, 255)) << "reached goal " << reached;   // the star, ringed
  EXPECT_TRUE(near(collision, 40, 40, 220)) << "collision " << collision;  // red
  EXPECT_TRUE(near(timeout, 0, 140, 255)) << "timeout " << timeout;        // orange
  // The ring round a reached goal: green, r + 5 = 10 px from its centre.
  const auto ring = img.at<cv::Vec3b>((40 - 1 - 30) * 8 + 4, 5 * 8 + 4 + 10);
  EXPECT_TRUE(near(ring, 60, 150, 30)) << "ring " << ring;
}
