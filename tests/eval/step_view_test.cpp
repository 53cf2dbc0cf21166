// run_episode's step callback (what the episode video draws): once before every move and
// once at the end, with the replanning planner's belief and a route from where the USV is.
#include <gtest/gtest.h>

#include "usv/eval/evaluation.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/route_planners.hpp"

using namespace usv;

namespace {

std::shared_ptr<const core::Grid> grid_with_wall() {
  const int w = 20, h = 12;
  std::vector<std::int8_t> cells(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 9; ++y) cells[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  return std::make_shared<const core::Grid>(w, h, 100.0, cells);
}

}  // namespace

TEST(RunEpisodeSteps, CallsBackBeforeEveryMoveAndOnceAtTheEndWithTheDStarBeliefAndRoute) {
  const auto grid = grid_with_wall();
  core::EpisodeConfig config;
  core::Episode env(grid, config);
  planning::DStarLitePlanner planner;
  planner.set_environment(grid, config);
  int calls = 0, ends = 0;
  const auto record =
      eval::run_episode(env, planner, {{2, 2}, {17, 2}}, 0, nullptr, [&](const eval::StepView& v) {
        EXPECT_EQ(v.env.steps(), calls) << "a frame per step, in order";
        ++calls;
        ASSERT_NE(v.planner.belief_map(), nullptr);
        EXPECT_TRUE(v.planner.belief_map()->seen(v.env.position())) << "this step's scan is in";
        if (v.action) {
          const auto route = v.planner.current_route();
          ASSERT_FALSE(route.empty()) << "step " << v.env.steps();
          EXPECT_EQ(route.front(), v.env.position()) << "step " << v.env.steps();
          EXPECT_EQ(route.back(), (core::Cell{17, 2}));
        } else {
          EXPECT_TRUE(v.env.done());
          ++ends;
        }
      });
  EXPECT_EQ(record.outcome, core::Outcome::kGoal);
  EXPECT_EQ(calls, record.steps + 1);
  EXPECT_EQ(ends, 1);
}

TEST(RunEpisodeSteps, AStarHasNoBeliefAndItsRouteIsTheGlobalPlan) {
  const auto grid = grid_with_wall();
  core::EpisodeConfig config;
  core::Episode env(grid, config);
  planning::RoutePlanner planner("astar", 1.0);
  planner.set_environment(grid, config);
  int calls = 0;
  eval::run_episode(env, planner, {{2, 2}, {17, 2}}, 0, nullptr, [&](const eval::StepView& v) {
    ++calls;
    EXPECT_EQ(v.planner.belief_map(), nullptr);
    EXPECT_EQ(v.planner.current_route(), planner.global_plan());
  });
  EXPECT_GT(calls, 15);
}

// After each move is out, and after the step callback has seen it, the planner gets
// after_action() (its deferred work, timed apart from the decision), once per step.
TEST(RunEpisodeSteps, GivesThePlannerAfterActionOncePerStepAfterTheCallbackSawTheMove) {
  struct Counting : planning::DStarLitePlanner {
    int after_actions = 0;
    void after_action() override {
      ++after_actions;
      DStarLitePlanner::after_action();
    }
  };
  const auto grid = grid_with_wall();
  core::EpisodeConfig config;
  core::Episode env(grid, config);
  Counting planner;
  planner.set_environment(grid, config);
  std::vector<double> decision_us, after_action_us;
  int seen_before = 0;
  const auto record = eval::run_episode(
      env, planner, {{2, 2}, {17, 2}}, 0, &decision_us,
      [&](const eval::StepView& v) {
        if (v.action) {
          EXPECT_EQ(planner.after_actions, v.env.steps()) << "not yet for this move";
        }
        ++seen_before;
      },
      &after_action_us);
  EXPECT_EQ(planner.after_actions, record.steps);
  EXPECT_EQ(after_action_us.size(), static_cast<std::size_t>(record.steps));
  EXPECT_EQ(decision_us.size(), static_cast<std::size_t>(record.steps));
  EXPECT_EQ(seen_before, record.steps + 1);
}
