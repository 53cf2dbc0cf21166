// usv train warns before training, as usv eval does, when the scenario's radar cannot see a
// diagonal move on a training chart's cells (RunOptions::on_warning).
#include <gtest/gtest.h>

#include "rl_test_support.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

std::vector<std::string> warnings_of_a_run(const std::string& radar) {
  test::TempDir dir;
  const auto chart = test::write_small_chart(dir);  // 100 m cells: a diagonal move is 141 m
  dir.write("scenario.yaml", "chart: " + chart.filename().string() +
                                 "\nstep_limit: 40\nradar: " + radar +
                                 "\nstart_goal:\n  mode: fixed\n  pairs:\n"
                                 "    - {start: [1, 3], goal: [6, 4]}\n");
  const TrainConfig config =
      load_train_config(dir.write("train.yaml", test::small_train_yaml(256)));
  RunOptions options;
  options.out_dir = dir.path() / "run";
  std::vector<std::string> warnings;
  options.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  run_training(config, options);
  return warnings;
}

TEST(TrainingWarnings, ARadarShorterThanADiagonalMoveIsNamedOnceWithTheConfigAndChart) {
  const auto warnings = warnings_of_a_run("{range_m: 120}");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("train.yaml"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("small.yaml"), std::string::npos) << warnings[0];
}

TEST(TrainingWarnings, ARadarThatSeesTheDiagonalGivesNone) {
  EXPECT_TRUE(warnings_of_a_run("{range_m: 150}").empty());
}

}  // namespace
}  // namespace usv::rl
