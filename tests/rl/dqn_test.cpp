// DQN on the 8x8 chart of learning_test.cpp: it must learn, repeat itself for a seed,
// and its model must run as a `policy` planner.
#include <gtest/gtest.h>

#include "rl_test_support.hpp"
#include "usv/rl/policy_planner.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

std::string dqn_yaml(long long steps, bool double_dqn = true) {
  return "algorithm: dqn\nscenario: scenario.yaml\nseed: 5\ntotal_steps: " + std::to_string(steps) +
         "\nobservation: {mode: egocentric, sensing: true}\n"
         "network: {conv_channels: [4], hidden: [32, 32], activation: tanh}\n"
         "dqn: {n_envs: 4, buffer_size: 5000, learning_starts: 500, batch_size: 32, "
         "train_frequency: 1,\n"
         "      target_update_interval: 200, learning_rate: 0.001, exploration_fraction: 0.4,\n"
         "      epsilon_end: 0.02, log_interval: 500, reward_scale: 0.05, double_dqn: " +
         std::string(double_dqn ? "true" : "false") + "}\nconvergence: {window: 20, band: 0.1}\n";
}

class DqnRun : public ::testing::Test {
 protected:
  void SetUp() override { test::write_soft_r1_scenario(dir_); }
  TempDir dir_;
};

TEST_F(DqnRun, LearnsToReachTheGoalRoundAWall) {
  const auto c = load_train_config(dir_.write("train.yaml", dqn_yaml(20000)));
  const auto result = run_training(c, {dir_.path() / "out", nullptr});
  EXPECT_GE(result.summary["final_success_rate"].get<double>(), 0.8) << result.summary.dump(2);
  const auto metrics = test::read_bytes(dir_.path() / "out" / "metrics.csv");
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')),
            "update,global_step,learning_rate,epsilon,td_loss,q_mean,gradient_steps,buffer_size,"
            "rollout_s,"
            "update_s,steps_per_s");
  PolicyPlanner planner(result.model_path.string(), true, 1);
  EXPECT_EQ(planner.algorithm(), "dqn");
}

TEST_F(DqnRun, SameSeedGivesIdenticalModelBytes) {
  for (bool double_dqn : {true, false}) {
    const auto c = load_train_config(dir_.write("train.yaml", dqn_yaml(2000, double_dqn)));
    run_training(c, {dir_.path() / "a", nullptr});
    run_training(c, {dir_.path() / "b", nullptr});
    EXPECT_EQ(test::read_bytes(dir_.path() / "a" / "model.safetensors"),
              test::read_bytes(dir_.path() / "b" / "model.safetensors"));
    EXPECT_EQ(test::read_bytes(dir_.path() / "a" / "episodes.csv"),
              test::read_bytes(dir_.path() / "b" / "episodes.csv"));
  }
}

TEST_F(DqnRun, RejectsAnOutOfRangeSetting) {
  const auto file =
      dir_.write("train.yaml", "algorithm: dqn\nscenario: scenario.yaml\ndqn: {tau: 1.5}\n");
  EXPECT_THROW(load_train_config(file), config::ConfigError);
}

}  // namespace
}  // namespace usv::rl
