// The planner's plan status travels with each episode into the evaluation JSON.
#include <gtest/gtest.h>

#include "usv/eval/evaluation.hpp"
#include "usv/planning/registry.hpp"

namespace usv::eval {
namespace {

// `rows` north row first: '.' water, '#' land.
std::shared_ptr<const core::Grid> grid(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h));
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x)
      occ[static_cast<std::size_t>((h - 1 - r) * w + x)] = rows[r][x] == '#' ? 100 : 0;
  return std::make_shared<const core::Grid>(w, h, 100.0, occ);
}

TEST(PlanStatus, AFailedPlanIsRecordedWithItsCodeAndMessage) {
  // The planner believes the start is on land; the truth is open water.
  const auto truth = grid({"......", "......", "......"});
  const auto believed = grid({"......", ".#....", "......"});
  auto planner = planning::make_planner(std::nullopt, std::string("astar"));
  planner->set_environment(believed, {});
  core::Episode env(truth, {});
  const EpisodeRecord r = run_episode(env, *planner, {{1, 1}, {5, 1}}, 0);
  EXPECT_EQ(r.plan_status.code, planning::PlanCode::kStartOccupied);
  const auto j = to_json(r);
  EXPECT_EQ(j.at("plan_status"), nlohmann::json::parse(R"({"code": "start_occupied",
                "message": "start (1, 1) is on land on the planner's 6x3 chart"})"));
  EXPECT_EQ(episode_from_json(j).plan_status, r.plan_status);
}

TEST(PlanStatus, ASuccessfulPlanLeavesTheRecordAsItWas) {
  const auto chart = grid({"......", "......", "......"});
  auto planner = planning::make_planner(std::nullopt, std::string("astar"));
  planner->set_environment(chart, {});
  core::Episode env(chart, {});
  const EpisodeRecord r = run_episode(env, *planner, {{1, 1}, {5, 1}}, 0);
  EXPECT_TRUE(r.plan_status.ok());
  const auto j = to_json(r);
  EXPECT_FALSE(j.contains("plan_status"));
  EXPECT_TRUE(episode_from_json(j).plan_status.ok());
}

TEST(PlanStatus, AnUnknownCodeInAFileIsNamed) {
  EpisodeRecord r;
  auto j = to_json(r);
  j["plan_status"] = {{"code", "lost"}, {"message", "?"}};
  try {
    episode_from_json(j);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown plan status \"lost\""), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace usv::eval
