#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/planning/registry.hpp"

using namespace usv;

namespace {
std::shared_ptr<const core::Grid> bay() {
  // A wall with one gap forces a detour: . water, # land (north row first).
  const std::vector<std::string> rows = {"..........", "..........", "#######...", "..........",
                                         ".........."};
  const int h = 5, w = 10;
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h));
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x)
      occ[static_cast<std::size_t>((h - 1 - r) * w + x)] = rows[r][x] == '#' ? 100 : 0;
  }
  return std::make_shared<const core::Grid>(w, h, 100.0, occ);
}
}  // namespace

TEST(Registry, BuildsEveryBuiltinPlannerByName) {
  for (const auto& type : {"astar", "dijkstra", "greedy"}) {
    auto p = planning::make_planner(std::nullopt, std::string(type));
    EXPECT_EQ(p->type(), type);
  }
}

TEST(Registry, NamesTheKnownTypesForAnUnknownOne) {
  try {
    planning::make_planner(std::nullopt, std::string("rrt"));
    FAIL();
  } catch (const planning::UnknownPlannerError& e) {
    EXPECT_NE(std::string(e.what()).find("rrt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("astar"), std::string::npos);
  }
}

TEST(Registry, ReportsAnUnknownPluginWithTheConfigFile) {
  usv::testing::TempDir dir;
  const auto f = dir.write("p.yaml", "plugin: nope\n");
  try {
    planning::make_planner(f.string(), std::nullopt);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml: plugin"), std::string::npos) << e.what();
  }
}

TEST(Registry, RejectsParametersAPlannerDoesNotHave) {
  usv::testing::TempDir dir;
  const auto f = dir.write("p.yaml", "plugin: astar\nheuristc: octile\n");
  EXPECT_THROW(planning::make_planner(f.string(), std::nullopt), config::ConfigError);
}

TEST(Registry, ListsEveryPlannersParameters) {
  const auto& registry = planning::builtin_registry();
  for (const auto& type : {"astar", "dijkstra", "greedy"}) {
    EXPECT_TRUE(registry.params(type).empty()) << type;
    EXPECT_FALSE(registry.description(type).empty()) << type;
  }
  const auto& dstar = registry.params("dstar_lite");
  ASSERT_EQ(dstar.size(), 6u);
  EXPECT_EQ(dstar[0].key, "unseen_land_cost");
  EXPECT_EQ(dstar[0].default_value, "0.0");
  EXPECT_EQ(dstar[0].range, "0 (off) or 1..1000000");
  EXPECT_EQ(dstar[1].key, "unseen_land_prior_cells");
  EXPECT_EQ(dstar[1].default_value, "0.0");
  EXPECT_EQ(dstar[1].range, "0 (off) or 1..1000000");
  EXPECT_EQ(dstar[2].key, "unseen_land_landmass_prior_cells");
  EXPECT_EQ(dstar[2].default_value, "0.0");
  EXPECT_EQ(dstar[2].range, "0 (off) or 1..1000000");
  EXPECT_EQ(dstar[3].key, "unknown_cost");
  EXPECT_EQ(dstar[3].default_value, "1.0");
  EXPECT_EQ(dstar[3].range, "1..1000000");
  EXPECT_EQ(dstar[4].key, "defer_repricing");
  EXPECT_EQ(dstar[4].default_value, "false");
  EXPECT_EQ(dstar[5].key, "tie_break");
  EXPECT_EQ(dstar[5].default_value, "\"action_order\"");
}

namespace {
// Each of `bodies` after "plugin: dstar_lite" is refused with a ConfigError naming the file
// and `key`; `ok` is accepted.
void expect_dstar_lite_configs_refused(const std::vector<std::string>& bodies,
                                       const std::string& key, const std::string& ok) {
  usv::testing::TempDir dir;
  for (const std::string& body : bodies) {
    const auto f = dir.write("d.yaml", "plugin: dstar_lite\n" + body);
    try {
      planning::make_planner(f.string(), std::nullopt);
      ADD_FAILURE() << body;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("d.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  const auto accepted = dir.write("ok.yaml", "plugin: dstar_lite\n" + ok);
  EXPECT_EQ(planning::make_planner(accepted.string(), std::nullopt)->type(), "dstar_lite");
}
}  // namespace

// Deferring the repricing of a cost that is not learned would change nothing: the config
// is wrong, and the error names the file and the key.
TEST(Registry, RefusesDeferredRepricingWithNothingLearnedNamingTheFileAndKey) {
  expect_dstar_lite_configs_refused(
      {"defer_repricing: true\n", "unseen_land_cost: 32\ndefer_repricing: true\n",
       "unseen_land_cost: 32\nunseen_land_prior_cells: 8\ndefer_repricing: 2\n"},
      "defer_repricing",
      "unseen_land_cost: 32\nunseen_land_prior_cells: 8\ndefer_repricing: true\n");
}

// Learning the cost of unseen land needs a cost to learn: alone, or out of range, the
// key is an error naming the file.
TEST(Registry, RefusesALearnedUnseenLandCostWithoutACostNamingTheFile) {
  expect_dstar_lite_configs_refused(
      {"unseen_land_prior_cells: 8\n", "unseen_land_cost: 0\nunseen_land_prior_cells: 8\n",
       "unseen_land_cost: 32\nunseen_land_prior_cells: 0.5\n"},
      "unseen_land_prior_cells", "unseen_land_cost: 32\nunseen_land_prior_cells: 8\n");
}

// Pricing each landmass apart needs a learned cost to price: alone, with a fixed cost, or
// out of range, the key is an error naming the file.
TEST(Registry, RefusesLandmassPricesWithNothingLearnedNamingTheFileAndKey) {
  expect_dstar_lite_configs_refused(
      {"unseen_land_landmass_prior_cells: 2\n",
       "unseen_land_cost: 32\nunseen_land_landmass_prior_cells: 2\n",
       "unseen_land_cost: 32\nunseen_land_prior_cells: 8\nunseen_land_landmass_prior_cells: 0.5\n"},
      "unseen_land_landmass_prior_cells",
      "unseen_land_cost: 32\nunseen_land_prior_cells: 8\nunseen_land_landmass_prior_cells: 2\n");
}

TEST(Registry, RefusesAnUnknownCostBelowOneNamingTheFileAndKey) {
  usv::testing::TempDir dir;
  for (const char* value : {"0.5", "0", "-2", "free"}) {
    const auto f =
        dir.write("d.yaml", std::string("plugin: dstar_lite\nunknown_cost: ") + value + "\n");
    try {
      planning::make_planner(f.string(), std::nullopt);
      FAIL() << value;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("d.yaml: unknown_cost"), std::string::npos) << e.what();
    }
  }
  const auto ok = dir.write("ok.yaml", "plugin: dstar_lite\nunknown_cost: 2\n");
  EXPECT_EQ(planning::make_planner(ok.string(), std::nullopt)->type(), "dstar_lite");
}

TEST(Registry, RefusesAnUnknownTieBreakNamingTheFileKeyAndChoices) {
  usv::testing::TempDir dir;
  for (const char* value : {"sideways", "0", "[goal_bearing]", "''"}) {
    const auto f =
        dir.write("d.yaml", std::string("plugin: dstar_lite\ntie_break: ") + value + "\n");
    try {
      planning::make_planner(f.string(), std::nullopt);
      FAIL() << value;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("d.yaml: tie_break"), std::string::npos) << e.what();
    }
  }
  const auto ok = dir.write("ok.yaml", "plugin: dstar_lite\ntie_break: goal_bearing\n");
  EXPECT_EQ(planning::make_planner(ok.string(), std::nullopt)->type(), "dstar_lite");
}

TEST(Registry, RefusesAnUnseenLandCostBelowOneNamingTheFileAndKey) {
  usv::testing::TempDir dir;
  const auto f = dir.write("d.yaml", "plugin: dstar_lite\nunseen_land_cost: 0.5\n");
  try {
    planning::make_planner(f.string(), std::nullopt);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml: unseen_land_cost"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("1..1000000"), std::string::npos) << e.what();
  }
  const auto ok = dir.write("ok.yaml", "plugin: dstar_lite\nunseen_land_cost: 32\n");
  EXPECT_EQ(planning::make_planner(ok.string(), std::nullopt)->type(), "dstar_lite");
}

TEST(Registry, NamesTheFileAndTheKnownKeysForAParameterAPlannerDoesNotHave) {
  usv::testing::TempDir dir;
  const auto f = dir.write("p.yaml", "plugin: greedy\nlookahead: 3\n");
  try {
    planning::make_planner(f.string(), std::nullopt);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml: lookahead: unknown key (known keys: plugin)"),
              std::string::npos)
        << e.what();
  }
}

TEST(RoutePlanners, ReachTheGoalAroundAWallOnTheOptimalPath) {
  const auto g = bay();
  for (const auto& type : {"astar", "dijkstra"}) {
    auto p = planning::make_planner(std::nullopt, std::string(type));
    core::Episode env(g, {});
    p->set_environment(g, {});
    const auto r = eval::run_episode(env, *p, {{0, 0}, {0, 4}}, 0);
    EXPECT_EQ(r.outcome, core::Outcome::kGoal) << type;
    EXPECT_NEAR(r.path_length_m, r.optimal_length_m, 1e-9);
    EXPECT_EQ(p->global_plan().front(), (core::Cell{0, 0}));
    EXPECT_EQ(p->global_plan().back(), (core::Cell{0, 4}));
  }
}

TEST(RoutePlanners, ReportTypedStatusNamingTheCellsForBadEndpoints) {
  const auto g = bay();
  auto p = planning::make_planner(std::nullopt, std::string("astar"));
  p->set_environment(g, {});
  using planning::PlanCode;
  using planning::PlanStatus;
  EXPECT_EQ(p->begin_episode({-1, 0}, {0, 4}),
            (PlanStatus{PlanCode::kStartOutsideMap,
                        "start (-1, 0) is outside the planner's 10x5 chart"}));
  EXPECT_EQ(
      p->begin_episode({0, 0}, {0, 9}),
      (PlanStatus{PlanCode::kGoalOutsideMap, "goal (0, 9) is outside the planner's 10x5 chart"}));
  EXPECT_EQ(p->begin_episode({0, 2}, {0, 4}),
            (PlanStatus{PlanCode::kStartOccupied,
                        "start (0, 2) is on land on the planner's 10x5 chart"}));
  EXPECT_EQ(
      p->begin_episode({0, 0}, {1, 2}),
      (PlanStatus{PlanCode::kGoalOccupied, "goal (1, 2) is on land on the planner's 10x5 chart"}));
  EXPECT_TRUE(p->begin_episode({0, 0}, {0, 4}).ok());
  EXPECT_TRUE(p->begin_episode({0, 0}, {0, 4}).message.empty());
}

TEST(RoutePlanners, ReportNoPathBetweenSeparateBasins) {
  std::vector<std::int8_t> occ(5 * 3, 0);
  for (int y = 0; y < 3; ++y) occ[static_cast<std::size_t>(y * 5 + 2)] = 100;
  const auto g = std::make_shared<const core::Grid>(5, 3, 1.0, occ);
  auto p = planning::make_planner(std::nullopt, std::string("astar"));
  p->set_environment(g, {});
  const auto status = p->begin_episode({0, 0}, {4, 0});
  EXPECT_EQ(status.code, planning::PlanCode::kNoPath);
  EXPECT_EQ(status.message, "no water route from (0, 0) to (4, 0) on the planner's 5x3 chart");
  EXPECT_EQ(planning::to_string(status),
            "no_path: no water route from (0, 0) to (4, 0) on the planner's 5x3 chart");
}

TEST(GreedyPlanner, CrossesOpenWaterStraightToTheGoal) {
  const auto g =
      std::make_shared<const core::Grid>(12, 12, 100.0, std::vector<std::int8_t>(144, 0));
  auto p = planning::make_planner(std::nullopt, std::string("greedy"));
  core::Episode env(g, {});
  p->set_environment(g, {});
  const auto r = eval::run_episode(env, *p, {{1, 1}, {10, 7}}, 0);
  EXPECT_EQ(r.outcome, core::Outcome::kGoal);
  EXPECT_NEAR(r.path_length_m, r.optimal_length_m, 1e-9);
}
