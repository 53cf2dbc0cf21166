// Discrete SAC on the 8x8 chart of learning_test.cpp.
#include <gtest/gtest.h>

#include "rl_test_support.hpp"
#include "usv/rl/policy_planner.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

std::string sac_yaml(long long steps, bool autotune = true) {
  return "algorithm: sac\nscenario: scenario.yaml\nseed: 5\ntotal_steps: " + std::to_string(steps) +
         "\nobservation: {mode: egocentric, sensing: true}\n"
         "network: {conv_channels: [4], hidden: [32, 32], activation: tanh}\n"
         "sac: {n_envs: 4, buffer_size: 5000, learning_starts: 500, batch_size: 32, "
         "train_frequency: 1,\n"
         "      actor_lr: 0.001, critic_lr: 0.001, alpha_lr: 0.001, log_interval: 500, "
         "reward_scale: 0.05,\n"
         "      target_entropy_scale: 0.3,\n"
         "      autotune: " +
         std::string(autotune ? "true" : "false") + "}\nconvergence: {window: 20, band: 0.1}\n";
}

class SacRun : public ::testing::Test {
 protected:
  void SetUp() override { test::write_soft_r1_scenario(dir_); }
  TempDir dir_;
};

TEST_F(SacRun, LearnsToReachTheGoalRoundAWall) {
  const auto c = load_train_config(dir_.write("train.yaml", sac_yaml(20000)));
  const auto result = run_training(c, {dir_.path() / "out", nullptr});
  EXPECT_GE(result.summary["final_success_rate"].get<double>(), 0.8) << result.summary.dump(2);
  const auto metrics = test::read_bytes(dir_.path() / "out" / "metrics.csv");
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')),
            "update,global_step,alpha,q_loss,actor_loss,entropy,gradient_steps,buffer_size,rollout_"
            "s,update_s,"
            "steps_per_s");
  PolicyPlanner planner(result.model_path.string(), true, 1);
  EXPECT_EQ(planner.algorithm(), "sac");
}

TEST_F(SacRun, SameSeedGivesIdenticalModelBytes) {
  const auto c = load_train_config(dir_.write("train.yaml", sac_yaml(2000)));
  run_training(c, {dir_.path() / "a", nullptr});
  run_training(c, {dir_.path() / "b", nullptr});
  EXPECT_EQ(test::read_bytes(dir_.path() / "a" / "model.safetensors"),
            test::read_bytes(dir_.path() / "b" / "model.safetensors"));
}

}  // namespace
}  // namespace usv::rl
