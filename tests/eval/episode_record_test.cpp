// Episode records: the summary figures the README tables quote, and the JSON round trip
// the logger and `usv eval` files rely on.
#include "usv/eval/episode_record.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace usv::eval {
namespace {

EpisodeRecord record(core::Outcome outcome, double path_m, double optimal_m, int steps = 10) {
  EpisodeRecord r;
  r.outcome = outcome;
  r.path_length_m = path_m;
  r.optimal_length_m = optimal_m;
  r.steps = steps;
  r.episode_return = steps * -1.0;
  return r;
}

TEST(Summarise, CountsOutcomesAndAveragesThePathRatioOverSuccessesOnly) {
  const std::vector<EpisodeRecord> episodes = {
      record(core::Outcome::kGoal, 120, 100),        // ratio 1.2
      record(core::Outcome::kGoal, 100, 100),        // ratio 1.0
      record(core::Outcome::kCollision, 50, 100),    // not in the ratio
      record(core::Outcome::kTimeout, 900, 100, 40),
      record(core::Outcome::kOutOfBounds, 10, 100),
  };
  const Summary s = summarise(episodes);
  EXPECT_EQ(s.episodes, 5);
  EXPECT_EQ(s.goals, 2);
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.out_of_bounds, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.4);
  EXPECT_DOUBLE_EQ(s.mean_path_length_ratio, 1.1);
  EXPECT_DOUBLE_EQ(s.mean_steps, 16.0);
  EXPECT_DOUBLE_EQ(s.mean_return, -16.0);
}

// SPL (Anderson et al. 2018): optimal / max(path, optimal) per goal, 0 per failure, over
// every episode with an optimum. A failure costs a whole episode however short its path.
TEST(Summarise, SplWeighsEachGoalByItsPathAndCountsEveryFailureAsZero) {
  const Summary s = summarise({
      record(core::Outcome::kGoal, 125, 100),     // 0.8
      record(core::Outcome::kGoal, 100, 100),     // 1.0
      record(core::Outcome::kGoal, 90, 100),      // shorter than the optimum (a diagonal's
                                                  // rounding): capped at 1
      record(core::Outcome::kTimeout, 100, 100),  // 0, though as long as the optimum
      record(core::Outcome::kGoal, 100, 0),       // no optimum: not counted
  });
  EXPECT_DOUBLE_EQ(s.spl, (0.8 + 1.0 + 1.0 + 0.0) / 4);
  EXPECT_DOUBLE_EQ(summarise({}).spl, 0.0);
}

TEST(Summarise, LeavesAGoalWithoutAnOptimumOutOfTheRatio) {
  const Summary s = summarise({record(core::Outcome::kGoal, 100, 0), record(core::Outcome::kGoal, 150, 100)});
  EXPECT_DOUBLE_EQ(s.mean_path_length_ratio, 1.5);
}

TEST(Summarise, AnEmptyRunIsAllZeros) {
  const Summary s = summarise({});
  EXPECT_EQ(s.episodes, 0);
  EXPECT_EQ(s.success_rate, 0.0);
  EXPECT_EQ(s.mean_path_length_ratio, 0.0);
}

TEST(EpisodeRecordJson, RoundTripsEveryField) {
  EpisodeRecord r = record(core::Outcome::kGoal, 123.5, 100.25, 7);
  r.index = 4;
  r.start = {1, 2};
  r.goal = {5, 6};
  r.path = {{1, 2}, {2, 3}, {5, 6}};
  const EpisodeRecord back = episode_from_json(to_json(r));
  EXPECT_EQ(back.index, 4);
  EXPECT_EQ(back.start, r.start);
  EXPECT_EQ(back.goal, r.goal);
  EXPECT_EQ(back.outcome, core::Outcome::kGoal);
  EXPECT_EQ(back.steps, 7);
  EXPECT_DOUBLE_EQ(back.path_length_m, 123.5);
  EXPECT_DOUBLE_EQ(back.optimal_length_m, 100.25);
  EXPECT_DOUBLE_EQ(back.episode_return, -7.0);
  EXPECT_EQ(back.path, r.path);
}

// A fleet's logger names each episode's vessel; one vessel's files keep the layout they had.
TEST(EpisodeRecordJson, CarriesTheVesselOnlyWhenThereIsOne) {
  EpisodeRecord r = record(core::Outcome::kGoal, 1.0, 1.0);
  EXPECT_FALSE(to_json(r).contains("vessel"));
  EXPECT_EQ(episode_from_json(to_json(r)).vessel, "");
  r.vessel = "/usv3";
  EXPECT_EQ(to_json(r).at("vessel"), "/usv3");
  EXPECT_EQ(episode_from_json(to_json(r)).vessel, "/usv3");
}

TEST(EpisodeRecordJson, AnUnknownOutcomeNameIsRejectedByName) {
  try {
    outcome_from_name("sunk");
    FAIL() << "accepted an unknown outcome";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown outcome \"sunk\"");
  }
  for (auto o : {core::Outcome::kGoal, core::Outcome::kCollision, core::Outcome::kOutOfBounds,
                 core::Outcome::kTimeout, core::Outcome::kRunning}) {
    EXPECT_EQ(outcome_from_name(core::outcome_name(o)), o);
  }
}

TEST(EvalReportJson, HoldsTheSummaryBesideTheEpisodes) {
  EvalReport report;
  report.chart = "zhoushan";
  report.planner = "astar";
  report.episodes = {record(core::Outcome::kGoal, 110, 100), record(core::Outcome::kTimeout, 500, 100)};
  const auto j = to_json(report);
  EXPECT_EQ(j.at("episodes").size(), 2u);
  EXPECT_DOUBLE_EQ(j.at("summary").at("success_rate").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("summary").at("mean_path_length_ratio").get<double>(), 1.1);
}

}  // namespace
}  // namespace usv::eval
