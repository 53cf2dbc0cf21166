// Episodes no planner can finish: `usv eval --chart BIG.yaml` with a scenario of random pairs
// and no max_separation_m ran 3 episodes of 76-190 km on the Aegean at 50 m, 400 moves each,
// and said only "timeouts 3". The count behind its warning.
#include <gtest/gtest.h>

#include <cmath>

#include "usv/eval/evaluation.hpp"
#include "usv/planning/registry.hpp"

using namespace usv;

namespace {

eval::EpisodeRecord with_optimum(double metres) {
  eval::EpisodeRecord r;
  r.optimal_length_m = metres;
  return r;
}

}  // namespace

TEST(EpisodesBeyondStepLimit, CountsTheGoalsFartherThanTheStepLimitsDiagonalsReach) {
  // 10 moves of 100 m cells reach at most 10 diagonals: 1414.2 m.
  const double reach = 10 * std::sqrt(2.0) * 100.0;
  const std::vector<eval::EpisodeRecord> episodes{with_optimum(500), with_optimum(reach), with_optimum(reach + 1),
                                                  with_optimum(1e6), with_optimum(0)};
  EXPECT_EQ(eval::episodes_beyond_step_limit(episodes, 100.0, 10), 2) << "a goal without a water path is not counted";
  EXPECT_EQ(eval::episodes_beyond_step_limit(episodes, 100.0, 10000), 0);
  EXPECT_EQ(eval::episodes_beyond_step_limit({}, 100.0, 10), 0);
}

// On a real episode: a goal 15 cells east is beyond 10 moves, and A* times out there.
TEST(EpisodesBeyondStepLimit, AgreesWithARealEpisodeThatTimesOut) {
  const int w = 20, h = 3;
  const auto grid = std::make_shared<const core::Grid>(w, h, 100.0,
                                                       std::vector<std::int8_t>(w * h, core::kFree));
  scenario::Scenario s;
  s.episode.step_limit = 10;
  s.start_goal.mode = scenario::StartGoalMode::kFixed;
  s.start_goal.pairs = {{{1, 1}, {16, 1}}, {{1, 1}, {8, 1}}};
  auto planner = planning::make_planner(std::nullopt, std::string("astar"));
  eval::EvaluationOptions options;
  options.episodes = 2;
  const auto report = eval::run_evaluation(grid, "strip", s, *planner, options);
  ASSERT_EQ(report.episodes.size(), 2u);
  EXPECT_EQ(report.episodes[0].outcome, core::Outcome::kTimeout);
  EXPECT_EQ(report.episodes[1].outcome, core::Outcome::kGoal);
  EXPECT_EQ(eval::episodes_beyond_step_limit(report.episodes, 100.0, 10), 1);
}
