// Learning-curve pictures: tick texts a person can read, and the learner named as the
// paper names it in the legend.
#include "usv/rl/curve.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "usv/rl/summary.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

TEST(TickLabel, WritesMillionsAndThousandsOfStepsShortly) {
  EXPECT_EQ(tick_label(1e6, 1e6), "1M");
  EXPECT_EQ(tick_label(1.5e6, 5e5), "1.5M");
  EXPECT_EQ(tick_label(4e6, 1e6), "4M");
  EXPECT_EQ(tick_label(250000, 50000), "250k");
  EXPECT_EQ(tick_label(20000, 10000), "20k");
  EXPECT_EQ(tick_label(5000, 1000), "5000");
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(-1e-12, 0.1), "0");
}

TEST(LearnerName, IsCnnPpoOnlyWhereTheNetworkConvolvesAnImage) {
  TrainConfig config;
  ObservationSpec with_radar;
  with_radar.sensing = true;
  ObservationSpec blind;
  blind.sensing = false;
  config.algorithm = "ppo";
  EXPECT_EQ(learner_name(config, with_radar), "CNN-PPO");
  EXPECT_EQ(learner_name(config, blind), "PPO");
  config.network.conv_channels.clear();
  EXPECT_EQ(learner_name(config, with_radar), "PPO");
  config.algorithm = "dqn";
  EXPECT_EQ(learner_name(config, blind), "DQN");
  config.algorithm = "sac";
  config.network.conv_channels = {8};
  EXPECT_EQ(learner_name(config, with_radar), "CNN-SAC");
}

}  // namespace
}  // namespace usv::rl

namespace usv::rl {
namespace {

TEST(DrawCurvePng, ShadesTheSpreadBandBehindTheLine) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("usv_curve_band_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  CurveSeries s;
  s.label = "CNN-PPO (3 seeds)";
  for (int i = 0; i <= 100; ++i) {
    s.steps.push_back(i);
    s.values.push_back(0.0);
    s.band_low.push_back(-10.0);
    s.band_high.push_back(10.0);
  }
  draw_curve_png({s}, dir / "band.png", "reward");
  const cv::Mat img = cv::imread((dir / "band.png").string());
  ASSERT_FALSE(img.empty());
  // Plot area 780 x 450 px from (90, 40); y from -11 to 11 with the 5 % padding.
  const auto at = [&](double x, double y) {
    return img.at<cv::Vec3b>(40 + 450 - static_cast<int>(std::lround((y + 11.0) / 22.0 * 450)),
                             90 + static_cast<int>(std::lround(x / 100.0 * 780)));
  };
  const cv::Vec3b white(255, 255, 255);
  EXPECT_NE(at(50, 5), white);      // inside the band: tinted
  EXPECT_EQ(at(50, 10.8), white);   // above it: paper
  EXPECT_NE(at(50, 5), at(50, 0));  // the line is darker than the band
  std::filesystem::remove_all(dir);
}

std::vector<EpisodeStats> alternating_episodes(int n) {
  // Returns swing 0, 100, 0, 100 ... as a run over two very different charts does.
  std::vector<EpisodeStats> out;
  for (int i = 0; i < n; ++i) {
    EpisodeStats e;
    e.end_step = 10LL * (i + 1);
    e.episode_return = i % 2 ? 100.0 : 0.0;
    out.push_back(e);
  }
  return out;
}

TEST(ReturnCurve, KeepsTheConvergenceWindowForAShortRun) {
  const auto c = return_curve(alternating_episodes(1000), 200, "PPO seed 1");
  EXPECT_EQ(c.window, 200);
  EXPECT_EQ(c.stride, 1u);
  ASSERT_EQ(c.series.values.size(), 1000u);
  EXPECT_EQ(c.series.label, "PPO seed 1");
  EXPECT_DOUBLE_EQ(c.series.values.back(), 50.0);
}

TEST(ReturnCurve, WidensTheWindowAndThinsThePointsOfALongRun) {
  const int n = 300000;  // a 1e7-step run's episodes
  const auto c = return_curve(alternating_episodes(n), 200, "CNN-PPO seed 1");
  EXPECT_EQ(c.window, n / 150);
  EXPECT_EQ(c.stride, static_cast<std::size_t>(n / 1500));
  EXPECT_LE(c.series.values.size(), 1501u);
  // The curve still ends at the run's last episode, with the mean that ends there.
  EXPECT_DOUBLE_EQ(c.series.steps.back(), 10.0 * n);
  EXPECT_DOUBLE_EQ(c.series.values.back(), 50.0);
  ASSERT_EQ(c.series.steps.size(), c.series.values.size());
  for (std::size_t i = 1; i < c.series.steps.size(); ++i)
    EXPECT_LT(c.series.steps[i - 1], c.series.steps[i]);
}

TEST(RedrawCurve, DrawsAFinishedRunAgainAndNamesWhatIsMissing) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("usv_redraw_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Missing summary: the error names it.
  try {
    redraw_curve(dir);
    FAIL() << "no summary.json, no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "summary.json")
      << R"({"algorithm": "ppo", "seed": 3, "observation_spec": {"image": [7, 15, 15]},)"
      << R"( "config": {"convergence": {"window": 200}, "network": {"conv_channels": [16]}}})";
  {
    std::ofstream csv(dir / "episodes.csv");
    csv << "end_step,env,return,length,outcome,chart\n";
    for (int i = 0; i < 500; ++i)
      csv << 10 * (i + 1) << ",0," << (i % 2 ? 100 : 0) << ",12,goal,0\n";
  }
  redraw_curve(dir);
  EXPECT_FALSE(cv::imread((dir / "curve.png").string()).empty());
  // A malformed row: the error names the file and the row.
  std::ofstream(dir / "episodes.csv", std::ios::app) << "12;0;oops\n";
  try {
    redraw_curve(dir);
    FAIL() << "a malformed row, no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("episodes.csv row 502"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace usv::rl
