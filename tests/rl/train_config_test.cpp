#include <gtest/gtest.h>

#include "rl_test_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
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
  // The belief-mode spec that `memory` gives on an 8 x 8 open chart (what a model trained
  // with it would record); throws as make_observation_spec does.
  static ObservationSpec belief_spec(const MemoryConfig& memory) {
    const core::Grid grid(8, 8, 100.0, std::vector<std::int8_t>(64, core::kFree));
    return make_observation_spec(ObservationMode::kBelief, true, grid, core::EpisodeConfig{},
                                 memory);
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

TEST_F(TrainConfigFile, TheImitationExperimentLoadsAndABadImitationWeightIsNamed) {
  const auto c =
      load_train_config(std::string(USV_SOURCE_DIR) + "/config/train/generalist_imitation.yaml");
  EXPECT_DOUBLE_EQ(c.ppo.imitation_coef, 1.0);
  EXPECT_FALSE(c.init_from.empty());
  for (const char* bad : {"-1", "101", "lots"}) {
    std::string yaml = test::small_train_yaml(1000);
    yaml.replace(yaml.find("critic_lr: 0.001}"), 17,
                 std::string("critic_lr: 0.001, imitation_coef: ") + bad + "}");
    test::expect_train_config_error(dir_, yaml, "imitation_coef", bad);
  }
}

// The architecture measurement (docs/generalisation.md, "Architectures") compares networks and crop
// sizes, so its configs must be the shipped stages' in everything but the one thing measured, or
// the comparison says nothing.
TEST_F(TrainConfigFile, TheArchitectureConfigsDifferFromTheShippedStagesOnlyInWhatTheyMeasure) {
  const std::string train = std::string(USV_SOURCE_DIR) + "/config/train/";
  for (const char* variant : {"wide", "deep", "crop"}) {
    const bool crop = std::string(variant) == "crop";
    for (const std::string stage : {"generalist_guided", "generalist"}) {
      const auto shipped = load_train_config(train + stage + ".yaml");
      const auto measured =
          load_train_config(train + "architecture/" + stage + "_" + variant + ".yaml");
      if (crop) {
        EXPECT_NE(measured.memory.crop_radius, shipped.memory.crop_radius) << stage;
      } else {
        EXPECT_NE(measured.network.conv_channels, shipped.network.conv_channels)
            << stage << " " << variant;
      }
      auto a = to_json(shipped), b = to_json(measured);
      for (auto* j : {&a, &b}) {  // what may differ: the one measured, and how paths are spelt
        if (crop) {
          j->at("observation").erase("crop_radius");
        } else {
          j->erase("network");
        }
        j->erase("init_from");
        j->erase("file");
        (*j)["scenario"] =
            std::filesystem::weakly_canonical(j->at("scenario").get<std::string>()).string();
      }
      EXPECT_EQ(a, b) << stage << " " << variant << ": " << a.dump() << "\n" << b.dump();
    }
  }
}

TEST_F(TrainConfigFile, ShippedThreeChartConfigTrainsOnEveryChart) {
  // The charts must agree on the radar image size; a short run proves they do.
  auto c =
      load_train_config(std::string(USV_SOURCE_DIR) + "/config/train/cnn_ppo_three_charts.yaml");
  ASSERT_EQ(c.scenario.chart_paths.size(), 3u);
  c.total_steps = 1500;
  const auto result = run_training(c, {dir_.path() / "out", nullptr});
  ASSERT_EQ(result.summary["charts"].size(), 3u);
  for (const auto& chart : result.summary["charts"])
    EXPECT_GT(chart["episodes"].get<int>(), 0) << chart;
  EXPECT_EQ(result.summary["observation_spec"]["radar_half_size"], 2);
}

TEST_F(TrainConfigFile, AScenariosNoGoZonesAreLandOnTheTrainingChart) {
  // A square of 2 x 2 cell centres in the chart frame (metres), on the small chart's open water.
  dir_.write(
      "scenario.yaml",
      "chart: small.yaml\nstep_limit: 40\nradar: {range_m: 150}\n"
      "start_goal:\n  mode: fixed\n  pairs:\n    - {start: [1, 3], goal: [6, 4]}\n"
      "no_go_zones:\n  - {name: anchorage, polygon: [[0, 0], [250, 0], [250, 250], [0, 250]]}\n");
  const auto file = dir_.write("train.yaml", test::small_train_yaml(1000));
  const TrainConfig c = load_train_config(file);
  ASSERT_EQ(c.scenario.no_go_zones.size(), 1u);
  const TrainingCharts charts = training_charts(c);
  ASSERT_EQ(charts.size(), 1u);
  const core::Grid plain = chart_io::load_chart(dir_.path() / "small.yaml").grid;
  EXPECT_EQ(charts[0].grid->water_cell_count(), plain.water_cell_count() - 4);
  int burnt = 0;
  for (int i = 0; i < plain.width() * plain.height(); ++i) {
    const core::Cell cell = plain.cell_at(i);
    if (plain.is_water(cell) && !charts[0].grid->is_water(cell)) ++burnt;
  }
  EXPECT_EQ(burnt, 4);
}

// A chart whose geo block makes its cells far from its resolution (100 m declared, 0.001° cells
// at 60° N: ~56 x 111 m) is said once, naming the file, before training starts.
TEST_F(TrainConfigFile, AChartWhoseCellsAreFarFromItsResolutionIsWarnedAbout) {
  std::string yaml = test::read_bytes(dir_.path() / "small.yaml");
  dir_.write("small.yaml", yaml +
                               "geo: {crs: EPSG:4326, west: 21.6, east: 21.608, south: 60.0, "
                               "north: 60.008, width: 8, height: 8}\n");
  const TrainConfig c = load_train_config(dir_.write("train.yaml", test::small_train_yaml(256)));
  std::vector<std::string> warnings;
  RunOptions options{dir_.path() / "out", nullptr};
  options.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  run_training(c, options);
  const auto said = std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("small.yaml: resolution 100 m, but its geo block makes the cells") !=
           std::string::npos;
  });
  EXPECT_EQ(said, 1) << (warnings.empty() ? "" : warnings.front());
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

TEST_F(TrainConfigFile, TheRoutesUnseenLandCostIsForGuidedModelsOnlyAndRecordedInTheirSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_unseen_land_cost: 32}\n",
      "observation.route_unseen_land_cost", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unseen_land_cost: 0.5}\n",
      "observation.route_unseen_land_cost", "0 (off) or 1..1000000");
  const auto c =
      load_train_config(dir_.write("train.yaml",
                                   "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: "
                                   "belief, guided: true, route_unseen_land_cost: 32}\n"));
  EXPECT_DOUBLE_EQ(c.memory.route.unseen_land, 32.0);
  const auto spec = belief_spec(c.memory);
  const auto j = to_json(spec);
  EXPECT_EQ(j.at("route_unseen_land_cost"), 32.0);
  EXPECT_EQ(observation_spec_from_json(j), spec);
  // Models made without it keep their bytes: the key is written only when set.
  MemoryConfig plain;
  plain.guided = true;
  EXPECT_FALSE(to_json(belief_spec(plain)).contains("route_unseen_land_cost"));
}

TEST_F(TrainConfigFile, TheRoutesDeferredRepricingIsForGuidedModelsOnlyAndRecordedInTheirSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_defer_repricing: true}\n",
      "observation.route_defer_repricing", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_defer_repricing: yes please}\n",
      "observation.route_defer_repricing", "boolean");
  const auto c = load_train_config(dir_.write(
      "train.yaml",
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unseen_land_cost: 32, route_unseen_land_prior_cells: 8, route_defer_repricing: "
      "true}\n"));
  EXPECT_TRUE(c.memory.route.defer_repricing);
  const auto spec = belief_spec(c.memory);
  EXPECT_EQ(to_json(spec).at("route_defer_repricing"), true);
}

TEST_F(TrainConfigFile, TheRoutesTieBreakIsForGuidedModelsOnlyAndRecordedInTheirSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_tie_break: goal_bearing}\n",
      "observation.route_tie_break", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_tie_break: left}\n",
      "observation.route_tie_break",
      "unknown route_tie_break \"left\" (known: action_order, "
      "goal_bearing)");
  const auto c = load_train_config(dir_.write(
      "train.yaml",
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_tie_break: goal_bearing}\n"));
  EXPECT_EQ(c.route_tie_break, planning::TieBreak::kGoalBearing);
  const core::Grid grid(8, 8, 100.0, std::vector<std::int8_t>(64, core::kFree));
  const auto spec = observation_spec_for(c, grid);
  EXPECT_EQ(spec.route_tie_break, planning::TieBreak::kGoalBearing);
  EXPECT_EQ(to_json(spec).at("route_tie_break"), "goal_bearing");
  EXPECT_EQ(observation_spec_from_json(to_json(spec)), spec);
  // Models made without it keep their bytes: the key is written only when set.
  MemoryConfig plain;
  plain.guided = true;
  EXPECT_FALSE(to_json(belief_spec(plain)).contains("route_tie_break"));
  // A spec that names another tie-break, or one for a model without a route, is refused.
  auto j = to_json(spec);
  j["route_tie_break"] = "left";
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
  j = to_json(belief_spec(MemoryConfig{}));
  j["route_tie_break"] = "goal_bearing";
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
}

TEST_F(TrainConfigFile, TheRoutesLandmassPricesAreForGuidedModelsOnlyAndRecordedInTheirSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_unseen_land_landmass_prior_cells: 2}\n",
      "observation.route_unseen_land_landmass_prior_cells", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unseen_land_cost: 32, route_unseen_land_prior_cells: 8, "
      "route_unseen_land_landmass_prior_cells: 0.5}\n",
      "observation.route_unseen_land_landmass_prior_cells", "0 (off) or 1..1000000");
  const auto c = load_train_config(dir_.write(
      "train.yaml",
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unseen_land_cost: 32, route_unseen_land_prior_cells: 8, "
      "route_unseen_land_landmass_prior_cells: 2}\n"));
  EXPECT_EQ(c.memory.route.landmass_prior_cells, 2.0);
  EXPECT_EQ(to_json(belief_spec(c.memory)).at("route_unseen_land_landmass_prior_cells"), 2.0);
}

TEST_F(TrainConfigFile, TheRoutesUnknownCostIsForGuidedModelsOnlyAndRecordedInTheirSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_unknown_cost: 2}\n",
      "observation.route_unknown_cost", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unknown_cost: 0.5}\n",
      "observation.route_unknown_cost", "1..1000000");
  const auto c = load_train_config(
      dir_.write("train.yaml",
                 "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: "
                 "true, chart_prior: false, route_unknown_cost: 2}\n"));
  EXPECT_DOUBLE_EQ(c.memory.route.unknown, 2.0);
  const auto spec = belief_spec(c.memory);
  const auto j = to_json(spec);
  EXPECT_EQ(j.at("route_unknown_cost"), 2.0);
  EXPECT_EQ(observation_spec_from_json(j), spec);
  // A spec read from a file is checked as a config is.
  auto bad = j;
  bad["route_unknown_cost"] = 0.5;
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
  bad["route_unknown_cost"] = 2.0;
  bad["guided"] = false;
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
}

TEST_F(TrainConfigFile, TheRoutesLearnedLandCostNeedsACostAndIsRecordedInTheSpec) {
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, "
      "route_unseen_land_prior_cells: 8}\n",
      "observation.route_unseen_land_prior_cells", "only for guided belief models");
  expect_error(
      "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: true, "
      "route_unseen_land_cost: 32, route_unseen_land_prior_cells: 0.5}\n",
      "observation.route_unseen_land_prior_cells", "0 (off) or 1..1000000");
  MemoryConfig no_cost;
  no_cost.guided = true;
  no_cost.route.unseen_land_prior_cells = 8;  // nothing to learn: the chart's land is a wall
  EXPECT_THROW(belief_spec(no_cost), std::invalid_argument);
  const auto c = load_train_config(
      dir_.write("train.yaml",
                 "algorithm: ppo\nscenario: scenario.yaml\nobservation: {mode: belief, guided: "
                 "true, route_unseen_land_cost: 32, route_unseen_land_prior_cells: 8}\n"));
  EXPECT_DOUBLE_EQ(c.memory.route.unseen_land_prior_cells, 8.0);
  const auto spec = belief_spec(c.memory);
  const auto j = to_json(spec);
  EXPECT_EQ(j.at("route_unseen_land_prior_cells"), 8.0);
  EXPECT_EQ(observation_spec_from_json(j), spec);
  // A model file's spec that breaks the rule is refused as the config would be.
  auto bad = j;
  bad["route_unseen_land_prior_cells"] = 0.5;
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
  bad = j;
  bad.erase("route_unseen_land_cost");
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
  MemoryConfig plain;
  plain.guided = true;
  plain.route.unseen_land = 32;
  EXPECT_FALSE(to_json(belief_spec(plain)).contains("route_unseen_land_prior_cells"));
}

TEST_F(TrainConfigFile, RejectsAKeyOfTheWrongType) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nppo: {n_envs: many}\n", "ppo.n_envs",
               "an integer");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nobservation: {sensing: maybe}\n",
               "observation.sensing", "boolean");
}

// 2^63 - 1 steps overflowed the round-up to whole batches: the run trained none and exited 0.
TEST_F(TrainConfigFile, RejectsStepsThatAreNotPositiveOrBeyondAnyRun) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\ntotal_steps: 0\n", "total_steps",
               "must be 1..1e+12");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\ntotal_steps: -5\n", "total_steps",
               "must be 1..1e+12");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\ntotal_steps: 9223372036854775807\n",
               "total_steps", "must be 1..1e+12");
}

TEST_F(TrainConfigFile, RejectsAMisspeltKey) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nppo: {actor_learning_rate: 0.1}\n",
               "actor_learning_rate", "");
}

TEST_F(TrainConfigFile, RejectsAnOutOfRangeValueNamingTheRange) {
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nppo: {gamma: 1.5}\n", "ppo.gamma",
               "must be 0..1, got 1.5");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nthreads: 3\n", "threads",
               "must be 1 or 2, got 3");
  expect_error("algorithm: dqn\nscenario: scenario.yaml\ndqn: {tau: 0}\n", "dqn.tau",
               "must be in (0, 1], got 0");
  expect_error("algorithm: ppo\nscenario: scenario.yaml\nnetwork: {hidden: [32, 0]}\n",
               "network.hidden", "every value must be positive, got 0");
}

TEST_F(TrainConfigFile, AModelRecordsTheSectionOfItsOwnLearnerOnly) {
  std::string yaml = test::small_train_yaml(5000);
  const auto ppo = to_json(load_train_config(dir_.write("train.yaml", yaml)));
  EXPECT_EQ(ppo.at("ppo").at("n_envs"), 4);
  EXPECT_FALSE(ppo.contains("dqn"));
  EXPECT_FALSE(ppo.contains("sac"));
  yaml.replace(yaml.find("algorithm: ppo"), 14, "algorithm: sac");
  const auto sac = to_json(load_train_config(dir_.write("train.yaml", yaml)));
  EXPECT_EQ(sac.at("sac").at("tau"), 0.005);
  EXPECT_FALSE(sac.contains("ppo"));
  EXPECT_FALSE(sac.contains("dqn"));
}

TEST_F(TrainConfigFile, TheRecordedConfigReadsBackAsTheSameConfig) {
  const auto c = load_train_config(dir_.write(
      "train.yaml", test::small_train_yaml(5000) + "shaping: {geodesic_per_cell: 0.5}\n"));
  auto recorded = to_json(c);
  recorded.erase("file");  // where it was read from, not a key
  EXPECT_EQ(recorded.at("shaping").at("geodesic_per_cell"), 0.5);
  auto again = to_json(load_train_config(dir_.write("again.yaml", recorded.dump())));
  again.erase("file");
  EXPECT_EQ(again, recorded);
}

TEST(TrainConfigKeys, ListsEveryKeyWithItsDefaultRangeAndDoc) {
  const TrainConfig defaults;  // named: GCC 12 warns on the default argument's temporary
  const auto rows = train_config_params().list(defaults);
  auto row = [&](const std::string& key) {
    for (const auto& r : rows)
      if (r.key == key) return r;
    ADD_FAILURE() << "no row " << key;
    return config::ParamInfo{};
  };
  EXPECT_EQ(row("algorithm").default_value, "(required)");
  EXPECT_EQ(row("algorithm").range, "dqn | ppo | sac");
  EXPECT_EQ(row("ppo.n_envs").default_value, "10");
  EXPECT_EQ(row("ppo.n_envs").range, "positive");
  EXPECT_EQ(row("dqn.tau").range, "in (0, 1]");
  EXPECT_EQ(row("threads").range, "1 or 2");
  EXPECT_EQ(row("network.hidden").default_value, "[64,64]");
  EXPECT_EQ(row("observation.coarse_scale").range, "0 (off) or 2..16");
  EXPECT_NE(row("observation.crop_radius").doc.find("mode belief only"), std::string::npos);
  for (const auto& r : rows) EXPECT_FALSE(r.doc.empty()) << r.key;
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
