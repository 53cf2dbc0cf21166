// Learning-curve pictures: tick texts a person can read, and the learner named as the
// paper names it in the legend.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "usv/rl/curve.hpp"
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
  const auto dir = std::filesystem::temp_directory_path() / ("usv_curve_band_" + std::to_string(::getpid()));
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
  EXPECT_NE(at(50, 5), white);       // inside the band: tinted
  EXPECT_EQ(at(50, 10.8), white);    // above it: paper
  EXPECT_NE(at(50, 5), at(50, 0));   // the line is darker than the band
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace usv::rl
