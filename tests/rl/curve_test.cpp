// Learning-curve pictures: tick texts a person can read, and the learner named as the
// paper names it in the legend.
#include <gtest/gtest.h>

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
