#include <gtest/gtest.h>

#include "rl_test_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/core/episode.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

class TrainConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto chart = test::write_small_chart(dir_);
    test::write_scenario(dir_, chart.filename().string());
  }
  // Expects a ConfigError whose message names `key` and contains `text`.
  void expect_error(const std::string& yaml, const std::string& key, const std::string& text) {
    test::expect_train_config_error(dir_, yaml, key, text);
  }
  TempDir dir_;
};

TEST_F(TrainConfigFile, ReadsEverySection) {
  const auto c = load_train_config(dir_.write("train.yaml", test::small_train_yaml(5000)));
  EXPECT_EQ(c.algorithm, "ppo");
  EXPECT_EQ(c.total_steps, 5000);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.observation_mode, ObservationMode::kEgocentric);
  EXPECT_EQ(c.ppo.batch(), 256);
  EXPECT_EQ(c.ppo.minibatch_size(), 128);
  EXPECT_EQ(c.network.conv_channels, std::vector<int>{4});
  EXPECT_DOUBLE_EQ(c.ppo.gamma, 0.99);
  EXPECT_EQ(c.scenario.start_goal.pairs.size(), 1u);
}

TEST_F(TrainConfigFile, ShippedConfigsLoad) {
  for (const char* name : {"cnn_ppo_zhoushan.yaml", "ppo_zhoushan.yaml"}) {  // PPO: Table 2
    const auto c = load_train_config(std::string(USV_SOURCE_DIR) + "/config/train/" + name);
    EXPECT_EQ(c.ppo.batch(), 1500) << name;
    EXPECT_DOUBLE_EQ(c.ppo.actor_lr, 1e-4) << name;
    EXPECT_DOUBLE_EQ(c.ppo.critic_lr, 3e-4) << name;
  }
}

TEST_F(TrainConfigFile, ShippedThreeChartConfigTrainsOnEveryChart) {
  // The charts must agree on the radar image size; a short run proves they do.
  auto c = load_train_config(std::string(USV_SOURCE_DIR) + "/config/train/cnn_ppo_three_charts.yaml");
  ASSERT_EQ(c.scenario.chart_paths.size(), 3u);
  c.total_steps = 1500;
  const auto result = run_training(c, {dir_.path() / "out", nullptr});
  ASSERT_EQ(result.summary["charts"].size(), 3u);
  for (const auto& chart : result.summary["charts"]) EXPECT_GT(chart["episodes"].get<int>(), 0) << chart;
  EXPECT_EQ(result.summary["observation_spec"]["radar_half_size"], 2);
}

TEST_F(TrainConfigFile, ShippedDqnAndModelConfigsLoad) {
  const std::string train = std::string(USV_SOURCE_DIR) + "/config/train/";
  EXPECT_EQ(load_train_config(train + "dqn_zhoushan.yaml").algorithm, "dqn");
  EXPECT_EQ(load_train_config(train + "sac_zhoushan.yaml").algorithm, "sac");
  for (const char* name : {"cnn_ppo", "ppo", "dqn", "sac"}) {
    EXPECT_EQ(load_train_config(train + name + "_zhoushan_egocentric.yaml").observation_mode,
              ObservationMode::kEgocentric)
        << name;
  }
  for (const char* name : {"exp5.yaml", "exp5_egocentric.yaml"}) {
    EXPECT_EQ(
        load_experiment(std::string(USV_SOURCE_DIR) + "/config/experiments/" + name).runs.size(),
        4u)
        << name;
  }
  const auto shipped =
      load_train_config(std::string(USV_SOURCE_DIR) + "/models/cnn_ppo_zhoushan.yaml");
  EXPECT_EQ(shipped.observation_mode, ObservationMode::kEgocentric);
  EXPECT_DOUBLE_EQ(shipped.scenario.episode.reward.closer, 1.0);
}

TEST_F(TrainConfigFile, RejectsAnUnknownAlgorithm) {
  expect_error("algorithm: ppo2\nscenario: scenario.yaml\n", "algorithm",
               "unknown algorithm \"ppo2\"");
}

TEST_F(TrainConfigFile, RejectsAnUnknownObservationMode) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: allocentric}\n",
               "observation.mode", "allocentric");
}

TEST_F(TrainConfigFile, RejectsAKeyOfTheWrongType) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nppo: {n_envs: many}\n", "ppo.n_envs",
               "an integer");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nobservation: {sensing: maybe}\n",
               "observation.sensing", "boolean");
}

TEST_F(TrainConfigFile, RejectsStepsThatAreNotPositive) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\ntotal_steps: 0\n", "total_steps",
               "positive");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\ntotal_steps: -5\n", "total_steps",
               "positive");
}

TEST_F(TrainConfigFile, RejectsAMisspeltKey) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nppo: {actor_learning_rate: 0.1}\n",
               "actor_learning_rate", "");
}

TEST_F(TrainConfigFile, RejectsAStartOnLandBeforeTraining) {
  test::write_scenario(
      dir_, "small.yaml",
      "start_goal:\n  mode: fixed\n  pairs:\n    - {start: [3, 4], goal: [6, 4]}\n");
  const auto c = load_train_config(dir_.write("train.yaml", test::small_train_yaml(1000)));
  try {
    run_training(c, {dir_.path() / "out", nullptr});
    FAIL() << "no error";
  } catch (const core::EpisodeSetupError& e) {
    EXPECT_NE(std::string(e.what()).find("(3, 4) is on land"), std::string::npos) << e.what();
  }
}

TEST_F(TrainConfigFile, RejectsAnOutputDirectoryThatCannotBeCreated) {
  const auto c = load_train_config(dir_.write("train.yaml", test::small_train_yaml(1000)));
  const auto blocker = dir_.write("a_file", "x");
  try {
    run_training(c, {blocker / "out", nullptr});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be created"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace usv::rl
