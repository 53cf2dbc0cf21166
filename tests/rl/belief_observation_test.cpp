// Mode belief (memory): the crop, the route channel, the coarse planes, the spec in
// model files, geodesic shaping, training worlds and the bad configs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "rl_test_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/config/config_node.hpp"
#include "usv/core/episode.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/planning/grid_search.hpp"
#include "usv/rl/observation.hpp"
#include "usv/rl/policy_planner.hpp"
#include "usv/rl/training_run.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

// 12 x 10 water with a wall x = 6, y = 0..6 (a way round at the north).
std::shared_ptr<const core::Grid> walled_grid() {
  std::vector<std::int8_t> occ(120, core::kFree);
  for (int y = 0; y <= 6; ++y) occ[static_cast<std::size_t>(y * 12 + 6)] = core::kOccupied;
  return std::make_shared<const core::Grid>(12, 10, 100.0, occ);
}
std::shared_ptr<const core::Grid> all_unknown(const core::Grid& g) {
  return std::make_shared<const core::Grid>(
      g.width(), g.height(), g.resolution(),
      std::vector<std::int8_t>(g.occupancy().size(), core::kUnknown));
}
core::EpisodeConfig cfg(double radar_m) {
  core::EpisodeConfig c;
  c.radar.range_m = radar_m;
  return c;
}
ObservationSpec belief_spec(const core::Grid& g, int r, bool guided, int coarse = 0) {
  MemoryConfig m;
  m.crop_radius = r;
  m.guided = guided;
  m.coarse_scale = coarse;
  return make_observation_spec(ObservationMode::kBelief, true, g, cfg(150), m);
}
// Plane p, crop cell (dx, dy).
float at(const std::vector<float>& v, const ObservationSpec& s, int p, int dx, int dy) {
  const int side = s.image_side(), r = s.crop_radius;
  return v[static_cast<std::size_t>(p * side * side + (dy + r) * side + (dx + r))];
}

TEST(BeliefObservation, CropShowsWhatTheRadarSawAndLeavesTheRestUnknown) {
  const auto truth = walled_grid();
  const auto spec = belief_spec(*truth, 4, false);
  EXPECT_EQ(spec.image_channels(), 3);
  EXPECT_EQ(spec.input_dim(), 3 * 81 + 3);
  core::Episode ep(truth, cfg(150));  // radar half size 1 on 100 m cells
  ep.reset({5, 3}, {10, 3});
  ObservationEncoder enc(spec);
  enc.begin_episode(*all_unknown(*truth), ep.config().motion, {5, 3}, {10, 3});
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  enc.encode(ep.observation(), v.data());
  EXPECT_EQ(at(v, spec, 0, 1, 0), 1.0f);   // the wall east of the USV, seen
  EXPECT_EQ(at(v, spec, 1, 1, 0), 0.0f);
  EXPECT_EQ(at(v, spec, 0, -1, 0), 0.0f);  // water west, seen
  EXPECT_EQ(at(v, spec, 1, 3, 3), 1.0f);   // beyond the radar: unknown
  EXPECT_EQ(at(v, spec, 0, -4, -4), 1.0f); // (1, -1) is off the chart: an obstacle
  EXPECT_EQ(at(v, spec, 2, 0, 0), 0.25f);  // one visit of the own cell
  // Scalars: the goal due east, 5 cells over the fixed scale of 100.
  EXPECT_NEAR(v[v.size() - 3], 1.0f, 1e-6);
  EXPECT_NEAR(v[v.size() - 2], 0.0f, 1e-6);
  EXPECT_NEAR(v[v.size() - 1], 0.05f, 1e-6);
  // The memory keeps what was seen: after a step west, the wall is still there.
  ep.step(core::Action::kWest);
  enc.encode(ep.observation(), v.data());
  EXPECT_EQ(at(v, spec, 0, 2, 0), 1.0f);
  EXPECT_EQ(at(v, spec, 2, 1, 0), 0.25f);  // visited once
}

// The coarse planes at a scale that is no power of two, by the USV near a corner: each crop
// cell is the share of its 5 x 5 block that is obstacle (off the chart counts), summed 1/25 at
// a time as the models were trained on (k times 1/25 is not that sum for k = 6), checked
// against that sum worked out here.
TEST(BeliefObservation, CoarsePlanesGiveEachBlocksObstacleShareWithOffChartCellsAsObstacles) {
  const auto truth = walled_grid();
  const auto spec = belief_spec(*truth, 2, false, 5);
  ASSERT_EQ(spec.image_channels(), 6);
  core::Episode ep(truth, cfg(150));
  const core::Cell at_cell{2, 8};
  ep.reset(at_cell, {10, 3});
  ObservationEncoder enc(spec);
  enc.begin_episode(*truth, ep.config().motion, at_cell, {10, 3});  // the chart known
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  enc.encode(ep.observation(), v.data());
  int partly_off = 0;
  for (int cy = -2; cy <= 2; ++cy) {
    for (int cx = -2; cx <= 2; ++cx) {
      float expected = 0.0f;
      int off = 0;
      for (int fy = 0; fy < 5; ++fy) {
        for (int fx = 0; fx < 5; ++fx) {
          const core::Cell c{at_cell.x + cx * 5 - 2 + fx, at_cell.y + cy * 5 - 2 + fy};
          const bool off_chart = c.x < 0 || c.y < 0 || c.x >= truth->width() || c.y >= truth->height();
          off += off_chart;
          if (off_chart || !truth->is_water(c)) expected += 1.0f / 25.0f;
        }
      }
      partly_off += off > 0 && off < 25;
      EXPECT_EQ(at(v, spec, 3, cx, cy), expected) << cx << "," << cy;  // coarse obstacle plane
      EXPECT_EQ(at(v, spec, 4, cx, cy), 0.0f) << cx << "," << cy;      // nothing unknown
    }
  }
  EXPECT_GT(partly_off, 0);  // blocks cut by the chart's edge were among them
}

TEST(BeliefObservation, GuidedRouteChannelAndWaypointFollowTheDStarLiteRoute) {
  const auto truth = walled_grid();
  const auto spec = belief_spec(*truth, 7, true);
  EXPECT_EQ(spec.image_channels(), 4);
  EXPECT_EQ(spec.scalar_dim(), 5);
  core::Episode ep(truth, cfg(150));
  ep.reset({4, 2}, {9, 2});
  ObservationEncoder enc(spec);
  enc.begin_episode(*truth, ep.config().motion, {4, 2}, {9, 2});  // known chart
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  enc.encode(ep.observation(), v.data());
  // The route goes north round the wall: the USV's cell and the cell north of it.
  EXPECT_EQ(at(v, spec, 3, 0, 0), 1.0f);
  EXPECT_EQ(at(v, spec, 3, 2, 0), 0.0f);  // not through the wall
  int on_route = 0;
  for (int dy = -7; dy <= 7; ++dy)
    for (int dx = -7; dx <= 7; ++dx) on_route += at(v, spec, 3, dx, dy) > 0.5f;
  EXPECT_GE(on_route, 8);
  // The waypoint 6 cells ahead lies to the north (the way round), not east at the goal.
  EXPECT_GT(v[v.size() - 1], 0.5f);
}

TEST(BeliefObservation, WithoutTheChartPriorTheMemoryIgnoresTheChartAndPlansOnTheRadarAlone) {
  const auto truth = walled_grid();
  MemoryConfig m;
  m.crop_radius = 7;
  m.guided = true;
  m.chart_prior = false;
  const auto spec = make_observation_spec(ObservationMode::kBelief, true, *truth, cfg(150), m);
  EXPECT_FALSE(spec.chart_prior);
  core::Episode ep(truth, cfg(150));  // radar half size 1: the wall 2 cells east is unseen
  ep.reset({4, 2}, {9, 2});
  ObservationEncoder enc(spec);
  enc.begin_episode(*truth, ep.config().motion, {4, 2}, {9, 2});  // given the true chart
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  enc.encode(ep.observation(), v.data());
  // The chart's wall at x = 6 is not in the memory: unknown, and the route runs east
  // straight at it (unknown assumed free), where the chart-prior route went north.
  EXPECT_EQ(at(v, spec, 0, 2, 0), 0.0f);
  EXPECT_EQ(at(v, spec, 1, 2, 0), 1.0f);
  EXPECT_EQ(at(v, spec, 3, 2, 0), 1.0f);
  EXPECT_NEAR(v[v.size() - 1], 0.0f, 1e-6);  // the waypoint bearing is due east
  // The setting is part of the model's spec, written only when off.
  const auto j = to_json(spec);
  EXPECT_EQ(j.at("chart_prior"), false);
  EXPECT_EQ(observation_spec_from_json(j), spec);
  EXPECT_FALSE(to_json(belief_spec(*truth, 7, true)).contains("chart_prior"));
}

TEST(BeliefObservation, CoarsePlanesAverageBlocksOfCells) {
  const auto truth = walled_grid();
  const auto spec = belief_spec(*truth, 2, false, 2);
  EXPECT_EQ(spec.image_channels(), 6);
  core::Episode ep(truth, cfg(1000));  // the radar sees the whole chart
  ep.reset({4, 3}, {10, 3});
  ObservationEncoder enc(spec);
  enc.begin_episode(*truth, ep.config().motion, {4, 3}, {10, 3});
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  enc.encode(ep.observation(), v.data());
  // Coarse block (1, 0) covers x = 5..6, y = 2..3: two of its four cells are wall.
  EXPECT_FLOAT_EQ(at(v, spec, 3, 1, 0), 0.5f);
  EXPECT_FLOAT_EQ(at(v, spec, 3, -1, 0), 0.0f);
  // Block (-2, -2) covers x = -1..0, y = -2..-1: off the chart.
  EXPECT_FLOAT_EQ(at(v, spec, 3, -2, -2), 1.0f);
}

TEST(BeliefObservation, SpecRoundTripsAndRejectsBadBeliefSettings) {
  const auto g = walled_grid();
  const auto spec = belief_spec(*g, 5, true, 4);
  const auto j = to_json(spec);
  EXPECT_EQ(observation_spec_from_json(j), spec);
  EXPECT_EQ(j.at("image"), nlohmann::json::array({7, 11, 11}));
  auto bad = j;
  bad["coarse_scale"] = 1;
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
  bad = j;
  bad.erase("crop_radius");
  EXPECT_THROW(observation_spec_from_json(bad), std::invalid_argument);
  // Stateless encoding of a memory spec is a programming error, not silence.
  core::Episode ep(g, cfg(150));
  ep.reset({1, 1}, {3, 3});
  std::vector<float> v(static_cast<std::size_t>(spec.input_dim()));
  EXPECT_THROW(encode_observation(spec, ep.observation(), v.data()), std::logic_error);
  // Any radar range fits a memory model; a radar model still checks its size.
  EXPECT_NO_THROW(check_compatible(spec, *g, cfg(900)));
}

TEST(GeodesicShaping, AddsTheDropInTrueGeodesicDistanceToEveryReward) {
  const auto truth = walled_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *truth, cfg(150));
  scenario::StartGoalConfig sg;
  sg.mode = scenario::StartGoalMode::kFixed;
  sg.pairs = {{{4, 2}, {9, 2}}};
  VecEnv plain(truth, cfg(150), sg, spec, 1, 5);
  VecEnv shaped(truth, cfg(150), sg, spec, 1, 5);
  rl::RewardShaping shaping;
  shaping.geodesic_per_cell = 2.0;
  shaped.set_shaping(shaping);
  const auto field = planning::distance_field_cells(*truth, core::MotionRules{}, {9, 2});
  // North twice (round the wall's end is further), then back: a loop pays nothing.
  const std::vector<int> moves{2, 2, 6, 6};
  double extra = 0.0;
  for (int a : moves) {
    plain.step({a});
    shaped.step({a});
    extra += shaped.rewards()[0] - plain.rewards()[0];
  }
  EXPECT_NEAR(extra, 0.0, 1e-5);
  // One step north from (4, 2): D drops by D(4,2) - D(4,3).
  shaped.step({2});
  plain.step({2});
  EXPECT_NEAR(shaped.rewards()[0] - plain.rewards()[0],
              2.0 * (field[2 * 12 + 4] - field[3 * 12 + 4]), 1e-5);
}

TEST(PathLengthShaping, ChargesEveryMoveItsLengthSoAZigzagPaysLessThanTheStraightLine) {
  const auto truth = walled_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *truth, cfg(150));
  scenario::StartGoalConfig sg;
  sg.mode = scenario::StartGoalMode::kFixed;
  sg.pairs = {{{2, 1}, {2, 8}}};  // the goal due north, west of the wall
  rl::RewardShaping shaping;
  shaping.geodesic_per_cell = 1.0;
  shaping.path_length_per_cell = 0.5;
  auto shaped_return = [&](const std::vector<int>& moves) {
    VecEnv plain(truth, cfg(150), sg, spec, 1, 5);
    VecEnv shaped(truth, cfg(150), sg, spec, 1, 5);
    shaped.set_shaping(shaping);
    double extra = 0.0;
    for (int a : moves) {
      plain.step({a});
      shaped.step({a});
      extra += shaped.rewards()[0] - plain.rewards()[0];
    }
    return extra;
  };
  // Two cells north either way: the potential pays both 2 cells; the straight line
  // sails 2 cells, the zigzag (NE, NW) 2 sqrt 2.
  const double straight = shaped_return({2, 2});
  const double zigzag = shaped_return({1, 3});
  EXPECT_NEAR(straight, 2.0 - 0.5 * 2.0, 1e-5);
  EXPECT_NEAR(zigzag, 2.0 - 0.5 * 2.0 * std::sqrt(2.0), 1e-5);
  EXPECT_LT(zigzag, straight);
}

class BeliefTrainConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto chart = test::write_small_chart(dir_);
    test::write_scenario(dir_, chart.filename().string());
  }
  void expect_error(const std::string& extra, const std::string& key, const std::string& text) {
    test::expect_train_config_error(dir_, test::small_train_yaml(5000, "belief") + extra, key, text);
  }
  TempDir dir_;
};

TEST_F(BeliefTrainConfig, NamesEveryBadKey) {
  const std::string base = test::small_train_yaml(5000, "belief");
  // Replace the observation block: the helper writes it inline on one line.
  auto with_obs = [&](const std::string& obs) {
    std::string y = base;
    const auto a = y.find("observation:");
    const auto b = y.find('\n', a);
    return y.replace(a, b - a, "observation: " + obs);
  };
  auto expect = [&](const std::string& yaml, const std::string& key, const std::string& text) {
    test::expect_train_config_error(dir_, yaml, key, text);
  };
  expect(with_obs("{mode: egocentric, sensing: true, crop_radius: 5}"), "crop_radius",
         "mode belief only");
  expect(with_obs("{mode: belief, sensing: false}"), "sensing", "sensing must be true");
  expect(with_obs("{mode: belief, sensing: true, crop_radius: 40}"), "crop_radius", "1..32");
  expect(with_obs("{mode: belief, sensing: true, coarse_scale: 1}"), "coarse_scale", "2..16");
  expect_error("shaping: {geodesic_per_cell: -1}\n", "geodesic_per_cell", "0..100");
  expect_error("knowledge: [{mode: sometimes}]\n", "mode", "sometimes");
  expect_error("knowledge: []\n", "knowledge", "at least one");
  expect_error("generated: {count: -2}\n", "count", "0..1000");
  std::string strided = base;
  strided.replace(strided.find("activation: tanh}"), 17, "activation: tanh, conv_stride: 3}");
  expect(strided, "conv_stride", "1 or 2");
}

TEST_F(BeliefTrainConfig, TrainingWorldsAreEveryChartInEveryKnowledgeMode) {
  const auto file = dir_.write(
      "train.yaml", test::small_train_yaml(5000, "belief") +
                        "knowledge: [{mode: known}, {mode: unknown}]\n"
                        "generated: {count: 2, seed: 9, chart: {width: 40, height: 30, rocks: 2, "
                        "channels: 1, bays: 1, feature_cells: 6}}\n");
  const auto c = load_train_config(file);
  const auto charts = training_charts(c);
  ASSERT_EQ(charts.size(), 6u);  // (small + 2 archipelagos) x 2 modes
  EXPECT_EQ(charts[0].believed, nullptr);  // known: the truth
  ASSERT_NE(charts[1].believed, nullptr);
  EXPECT_EQ(charts[1].believed->occupancy()[0], core::kUnknown);
  EXPECT_NE(charts[2].name.find("archipelago seed 9"), std::string::npos);
  EXPECT_EQ(charts[2].grid->width(), 40);
  // The config the model file records says which worlds it was trained on.
  const auto j = to_json(c);
  EXPECT_EQ(j.at("knowledge").size(), 2u);
  EXPECT_EQ(j.at("generated").at("count"), 2);
}

TEST_F(BeliefTrainConfig, AShortGuidedRunTrainsAndItsModelPlansWithTheSameMemory) {
  const auto file = dir_.write(
      "train.yaml",
      test::small_train_yaml(1024, "belief") + "knowledge: [{mode: known}, {mode: unknown}]\n");
  std::string yaml = test::read_bytes(file);
  yaml.replace(yaml.find("observation: {mode: belief, sensing: true}"),
               std::string("observation: {mode: belief, sensing: true}").size(),
               "observation: {mode: belief, sensing: true, crop_radius: 3, guided: true, coarse_scale: 2}\n"
               "shaping: {geodesic_per_cell: 1}");
  dir_.write("train.yaml", yaml);
  const auto c = load_train_config(file);
  RunOptions options;
  options.out_dir = dir_.path() / "out";
  const auto result = run_training(c, options);
  EXPECT_GE(result.summary.at("total_steps").get<long long>(), 1024);
  ASSERT_TRUE(std::filesystem::exists(result.model_path));
  // The model runs as a planner on an unknown chart, rebuilding its memory from scans.
  PolicyPlanner planner(result.model_path.string(), true, 1);
  const auto grid = std::make_shared<const core::Grid>(chart_io::load_chart(c.scenario.chart_path).grid);
  knowledge::KnowledgeConfig unknown;
  unknown.mode = knowledge::KnowledgeMode::kUnknown;
  eval::EvaluationOptions eo;
  eo.episodes = 2;
  const auto report = eval::run_evaluation(knowledge::make_world(grid, unknown), unknown.mode,
                                           "small", c.scenario, planner, eo);
  EXPECT_EQ(report.knowledge, "unknown");
  EXPECT_EQ(report.episodes.size(), 2u);
  EXPECT_GT(report.episodes[0].optimal_length_m, 0.0);  // of the truth, not of the unknown chart
}

// ppo.route_ties: every move sampled in training is one of the route's equally short ones. On
// the known chart the route's search is exact, so every episode, from the first update on,
// reaches the goal in the fewest moves, where the same run without the setting collides and
// wanders while it learns.
TEST_F(BeliefTrainConfig, RouteTiesSampleOnlyTheRoutesEquallyShortMoves) {
  auto run = [&](bool ties) {
    std::string yaml = test::small_train_yaml(1024, "belief") + "knowledge: [{mode: known}]\n";
    yaml.replace(yaml.find("observation: {mode: belief, sensing: true}"),
                 std::string("observation: {mode: belief, sensing: true}").size(),
                 "observation: {mode: belief, sensing: true, crop_radius: 3, guided: true, "
                 "coarse_scale: 2}");
    if (ties) yaml.replace(yaml.find("ppo: {"), 6, "ppo: {route_ties: true, ");
    const auto c = load_train_config(dir_.write("train.yaml", yaml));
    EXPECT_EQ(c.ppo.route_ties, ties);
    EXPECT_EQ(to_json(c).at("ppo").contains("route_ties"), ties);  // older models' bytes stand
    RunOptions options;
    options.out_dir = dir_.path() / (ties ? "ties" : "free");
    run_training(c, options);
    std::ifstream csv(options.out_dir / "episodes.csv");
    std::string line;
    std::getline(csv, line);                       // header
    std::vector<std::pair<int, std::string>> out;  // length, outcome
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string end, env, ret, length, outcome;
      std::getline(row, end, ',');
      std::getline(row, env, ',');
      std::getline(row, ret, ',');
      std::getline(row, length, ',');
      std::getline(row, outcome, ',');
      out.emplace_back(std::stoi(length), outcome);
    }
    return out;
  };
  // (1, 3) to (6, 4) round the wall: 6 moves.
  const auto tied = run(true);
  ASSERT_GT(tied.size(), 50u);
  for (const auto& [length, outcome] : tied) {
    EXPECT_EQ(outcome, "goal");
    EXPECT_EQ(length, 6);
  }
  const auto free = run(false);
  EXPECT_TRUE(std::any_of(free.begin(), free.end(),
                          [](const auto& e) { return e.second != "goal" || e.first > 6; }));
}

TEST_F(BeliefTrainConfig, RouteTiesAreForGuidedBeliefModelsOnly) {
  dir_.write("train.yaml", test::small_train_yaml(1024, "belief"));
  std::string yaml = test::small_train_yaml(1024, "belief");
  yaml.replace(yaml.find("ppo: {"), 6, "ppo: {route_ties: true, ");
  test::expect_train_config_error(dir_, yaml, "route_ties", "guided");
}

}  // namespace
}  // namespace usv::rl
