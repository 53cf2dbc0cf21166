#include "usv/rl/policy_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rl_test_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/grid_search.hpp"
#include "usv/planning/registry.hpp"
#include "usv/rl/ppo.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

std::shared_ptr<const core::Grid> open_grid(int w = 8, int h = 8) {
  return std::make_shared<const core::Grid>(w, h, 100.0,
                                            std::vector<std::int8_t>(w * h, core::kFree));
}

core::EpisodeConfig radar(double range_m) {
  core::EpisodeConfig c;
  c.radar.range_m = range_m;
  return c;
}

// A model with an untrained actor whose head biases are set to the given (action, value)
// pairs, so that the outputs, nearly input-independent, rank the actions by them.
std::string write_model_with_biases(const TempDir& dir, const ObservationSpec& spec,
                                    const std::vector<std::pair<core::Action, float>>& biases,
                                    const std::string& name) {
  const NetworkConfig net{{4}, {16}, nn::Activation::tanh};
  nn::Rng rng(1);
  nn::Network actor(actor_architecture(net, spec), rng, {std::sqrt(2.0), 0.01});
  nn::Network critic(critic_architecture(net, spec), rng);
  for (const auto& p : actor.parameters()) {
    if (p.name != "head.bias") continue;
    for (const auto& [action, value] : biases) (*p.value)(static_cast<int>(action), 0) = value;
  }
  const auto path = (dir.path() / name).string();
  nn::save_networks(path, {{"actor", &actor}, {"critic", &critic}},
                    {{"algorithm", "ppo"}, {"observation_spec", to_json(spec).dump()}});
  return path;
}

// A model whose head bias makes action `favourite` the argmax.
std::string write_model(const TempDir& dir, const ObservationSpec& spec, int favourite = 2,
                        const std::string& name = "model.safetensors") {
  return write_model_with_biases(dir, spec, {{core::action_from_int(favourite), 5.0f}}, name);
}

// For the route settings' refusals: an egocentric model (no route) as ego.safetensors and a
// guided belief model (a route) as guided.safetensors in `dir`; returns the guided one's path.
std::string write_models_without_and_with_a_route(const TempDir& dir, const core::Grid& grid) {
  write_model(dir, make_observation_spec(ObservationMode::kEgocentric, true, grid, radar(100)), 0,
              "ego.safetensors");
  MemoryConfig guided;
  guided.guided = true;
  return write_model(
      dir, make_observation_spec(ObservationMode::kBelief, true, grid, radar(100), guided), 0,
      "guided.safetensors");
}

// make_planner(config) must refuse with an E whose message holds every one of `needles`.
template <class E>
void expect_refused(const std::filesystem::path& config, const std::vector<std::string>& needles) {
  try {
    planning::make_planner(config.string(), std::nullopt);
    ADD_FAILURE() << "no error for " << config;
  } catch (const E& e) {
    for (const auto& needle : needles)
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PolicyPlanner, ChoosesTheArgmaxOfTheActor) {
  TempDir dir;
  const auto grid = open_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100));
  PolicyPlanner planner(write_model(dir, spec, 3), true, 1);
  planner.set_environment(grid, radar(100));
  core::Episode env(grid, radar(100));
  env.reset({2, 2}, {6, 6});
  EXPECT_TRUE(planner.begin_episode({2, 2}, {6, 6}).ok());
  EXPECT_EQ(planner.next_action(env.observation()), core::Action::kNorthWest);
  EXPECT_EQ(planner.algorithm(), "ppo");
}

TEST(PolicyPlanner, IsBuiltFromAPlannerConfigWithAModelPathRelativeToIt) {
  TempDir dir;
  const auto grid = open_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100));
  std::filesystem::create_directories(dir.path() / "models");
  write_model(dir, spec, 0, "models/m.safetensors");
  const auto cfg =
      dir.write("policy.yaml",
                "plugin: policy\nmodel: models/m.safetensors\ndeterministic: false\nseed: 4\n");
  register_policy_planner();
  auto planner = planning::make_planner(cfg.string(), std::nullopt);
  EXPECT_EQ(planner->type(), "policy");
  planner->set_environment(grid, radar(100));
  core::Episode env(grid, radar(100));
  env.reset({2, 2}, {6, 6});
  planner->begin_episode({2, 2}, {6, 6});
  // Logit 5 against 0: sampling picks action 0 most of the time, but not always.
  int east = 0;
  for (int i = 0; i < 200; ++i)
    east += planner->next_action(env.observation()) == core::Action::kEast;
  EXPECT_GT(east, 150);
  EXPECT_LT(east, 200);
}

TEST(PolicyPlanner, RejectsAnUnknownKeyInItsConfig) {
  TempDir dir;
  const auto cfg = dir.write("policy.yaml", "plugin: policy\nmodel: m.safetensors\nargmax: true\n");
  register_policy_planner();
  EXPECT_THROW(planning::make_planner(cfg.string(), std::nullopt), config::ConfigError);
}

TEST(PolicyPlanner, NamesTheValueOfAParameterOfTheWrongType) {
  TempDir dir;
  const auto cfg =
      dir.write("policy.yaml", "plugin: policy\nmodel: m.safetensors\nshield: sometimes\n");
  register_policy_planner();
  expect_refused<config::ConfigError>(cfg, {"policy.yaml: shield: expected a boolean"});
}

TEST(PolicyPlanner, ListsItsParametersWithDefaultsAndDocs) {
  register_policy_planner();
  const auto& params = planning::builtin_registry().params("policy");
  ASSERT_EQ(params.size(), 14u);
  EXPECT_EQ(params[0].key, "model");
  EXPECT_EQ(params[0].type, "path");
  EXPECT_EQ(params[0].default_value, "(required)");
  EXPECT_EQ(params[1].key, "deterministic");
  EXPECT_EQ(params[1].default_value, "true");
  EXPECT_EQ(params[2].key, "seed");
  EXPECT_EQ(params[2].default_value, "1");
  EXPECT_EQ(params[3].key, "shield");
  EXPECT_EQ(params[3].default_value, "false");
  EXPECT_EQ(params[4].key, "revisit_limit");
  EXPECT_EQ(params[4].default_value, "0");
  EXPECT_EQ(params[5].key, "route_margin");
  EXPECT_EQ(params[5].default_value, "0.0");
  EXPECT_EQ(params[6].key, "ensemble");
  EXPECT_EQ(params[6].default_value, "none");
  EXPECT_EQ(params[7].key, "route_unseen_land_cost");
  EXPECT_EQ(params[7].default_value, "the model's");
  EXPECT_EQ(params[8].key, "route_unseen_land_prior_cells");
  EXPECT_EQ(params[8].default_value, "the model's");
  EXPECT_EQ(params[9].key, "route_unknown_cost");
  EXPECT_EQ(params[9].default_value, "the model's");
  EXPECT_EQ(params[10].key, "route_defer_repricing");
  EXPECT_EQ(params[10].default_value, "the model's");
  EXPECT_EQ(params[12].key, "route_tie_tolerance");
  EXPECT_EQ(params[12].default_value, "off");
  EXPECT_EQ(params[13].key, "route_tie_break");
  EXPECT_EQ(params[13].default_value, "\"model\"");
  EXPECT_EQ(params[11].key, "route_unseen_land_landmass_prior_cells");
  EXPECT_EQ(params[11].default_value, "the model's");
  for (const auto& p : params) EXPECT_FALSE(p.doc.empty()) << p.key;
}

// A route cost for a model that has no route on the chart would change nothing: the
// config is wrong, and the error says which model and key.
TEST(PolicyPlanner, RefusesARouteCostForAModelWithoutARouteOnTheChart) {
  TempDir dir;
  const auto grid = open_grid();
  const auto ego = make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100));
  MemoryConfig pure;
  pure.guided = true;
  pure.chart_prior = false;
  const auto pure_spec =
      make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), pure);
  register_policy_planner();
  for (const auto& [name, spec] :
       {std::pair{"ego.safetensors", ego}, std::pair{"pure.safetensors", pure_spec}}) {
    write_model(dir, spec, 0, name);
    const auto cfg = dir.write(
        "p.yaml", std::string("plugin: policy\nmodel: ") + name + "\nroute_unseen_land_cost: 32\n");
    expect_refused<nn::ModelFileError>(cfg, {name, "route_unseen_land_cost"});
  }
  const auto bad = dir.write(
      "bad.yaml", "plugin: policy\nmodel: ego.safetensors\nroute_unseen_land_cost: 0.5\n");
  expect_refused<config::ConfigError>(
      bad, {"bad.yaml: route_unseen_land_cost: must be 0 (off) or 1..1000000"});
}

// Learning the route's land cost needs a route that may cross the chart's land: on a
// model without a route on the chart, or with the chart's land a wall, it is an error.
TEST(PolicyPlanner, RefusesALearnedRouteCostWhereTheRouteCannotCrossLand) {
  TempDir dir;
  const auto grid = open_grid();
  MemoryConfig pure, guided;
  pure.guided = guided.guided = true;
  pure.chart_prior = false;
  register_policy_planner();
  write_model(dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), pure),
              0, "pure.safetensors");
  write_model(dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), guided),
              0, "guided.safetensors");
  for (const char* body : {"model: pure.safetensors\nroute_unseen_land_cost: 32\n",
                           "model: guided.safetensors\n",  // its own cost: 0, a wall
                           "model: guided.safetensors\nroute_unseen_land_cost: 0\n"}) {
    const auto cfg = dir.write(
        "p.yaml", std::string("plugin: policy\n") + body + "route_unseen_land_prior_cells: 8\n");
    expect_refused<nn::ModelFileError>(cfg, {"route_unseen_land_prior_cells"});
  }
  const auto ok = dir.write("ok.yaml",
                            "plugin: policy\nmodel: guided.safetensors\nroute_unseen_land_cost: "
                            "32\nroute_unseen_land_prior_cells: 8\n");
  EXPECT_NO_THROW(planning::make_planner(ok.string(), std::nullopt));
  const auto bad = dir.write("bad.yaml",
                             "plugin: policy\nmodel: guided.safetensors\nroute_unseen_land_cost: "
                             "32\nroute_unseen_land_prior_cells: 0.5\n");
  expect_refused<config::ConfigError>(
      bad, {"bad.yaml: route_unseen_land_prior_cells: must be 0 (off) or 1..1000000"});
}

// A model trained with the route learning its cost keeps that unless the planner config
// says otherwise: a count of its own, 0 to keep the cost fixed, or the chart's land a wall.
TEST(PolicyPlanner, TheConfigsLearnedRouteCostReplacesTheModels) {
  TempDir dir;
  const auto grid = open_grid();
  MemoryConfig learned;
  learned.guided = true;
  learned.route.unseen_land = 32;
  learned.route.unseen_land_prior_cells = 8;
  const auto path = write_model(
      dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), learned), 0,
      "learned.safetensors");
  EXPECT_EQ(PolicyPlanner(path, true, 1).spec().route.unseen_land_prior_cells, 8.0);
  PolicyOptions two, zero, wall_options;
  two.route_unseen_land_prior_cells = 2.0;
  zero.route_unseen_land_prior_cells = 0.0;
  wall_options.route_unseen_land_cost = 0.0;
  EXPECT_EQ(PolicyPlanner(path, true, 1, two).spec().route.unseen_land_prior_cells, 2.0);
  EXPECT_EQ(PolicyPlanner(path, true, 1, zero).spec().route.unseen_land_prior_cells, 0.0);
  const PolicyPlanner wall(path, true, 1, wall_options);
  EXPECT_EQ(wall.spec().route.unseen_land, 0.0);
  EXPECT_EQ(wall.spec().route.unseen_land_prior_cells, 0.0);
}

// The route's price of unknown cells: any guided model's route has one, with or without
// the chart (the pure generalist's is all unknown at the start); a model without a route,
// or a price below 1, is refused naming the model or the file and key. Given, it replaces
// the model's; absent, the model's (1 unless trained with another) stands.
TEST(PolicyPlanner, TheConfigsUnknownCostReplacesTheModelsForAnyGuidedModel) {
  TempDir dir;
  const auto grid = open_grid();
  MemoryConfig pure, unguided;
  pure.guided = true;
  pure.chart_prior = false;
  register_policy_planner();
  write_model(dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), pure),
              0, "pure.safetensors");
  write_model(dir,
              make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), unguided), 0,
              "unguided.safetensors");
  const auto refused =
      dir.write("p.yaml", "plugin: policy\nmodel: unguided.safetensors\nroute_unknown_cost: 2\n");
  expect_refused<nn::ModelFileError>(refused, {"unguided.safetensors", "route_unknown_cost"});
  const auto bad =
      dir.write("bad.yaml", "plugin: policy\nmodel: pure.safetensors\nroute_unknown_cost: 0.5\n");
  expect_refused<config::ConfigError>(bad, {"bad.yaml: route_unknown_cost: must be 1..1000000"});
  const std::string path = (dir.path() / "pure.safetensors").string();
  EXPECT_EQ(PolicyPlanner(path, true, 1).spec().route.unknown, 1.0);
  PolicyOptions two;
  two.route_unknown_cost = 2.0;
  EXPECT_EQ(PolicyPlanner(path, true, 1, two).spec().route.unknown, 2.0);
  // A model trained with the price keeps it, and says so in its file.
  pure.route.unknown = 3.0;
  const auto priced = write_model(
      dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), pure), 0,
      "priced.safetensors");
  EXPECT_EQ(PolicyPlanner(priced, true, 1).spec().route.unknown, 3.0);
  EXPECT_EQ(to_json(PolicyPlanner(priced, true, 1).spec()).at("route_unknown_cost"), 3.0);
  EXPECT_FALSE(to_json(PolicyPlanner(path, true, 1).spec()).contains("route_unknown_cost"));
}

namespace {
// Two guided belief models in `dir` for the route settings that need a learned price:
// fixed.safetensors, whose route prices unseen charted land at a fixed 32, and
// learned.safetensors, which learns that price (prior 8 cells). Returns the learned one's path.
struct PricedModels {
  MemoryConfig fixed, learned;
  std::string learned_path;
};
PricedModels write_priced_models(const TempDir& dir, const core::Grid& grid) {
  PricedModels m;
  m.fixed.guided = m.learned.guided = true;
  m.fixed.route.unseen_land = m.learned.route.unseen_land = 32;
  m.learned.route.unseen_land_prior_cells = 8;
  register_policy_planner();
  write_model(dir, make_observation_spec(ObservationMode::kBelief, true, grid, radar(100), m.fixed),
              0, "fixed.safetensors");
  m.learned_path = write_model(
      dir, make_observation_spec(ObservationMode::kBelief, true, grid, radar(100), m.learned), 0,
      "learned.safetensors");
  return m;
}
}  // namespace

// Deferring the route's repricing (planning::RouteCosts::defer_repricing) needs a route
// that learns its price: for any other model the config is refused naming the model and
// key. Given, it replaces the model's; a model trained with it says so in its spec, and a
// spec that defers with nothing learned is refused.
TEST(PolicyPlanner, TheConfigsDeferredRepricingNeedsALearnedRouteCost) {
  TempDir dir;
  const auto grid = open_grid();
  const auto [fixed, learned, path] = write_priced_models(dir, *grid);
  const auto refused = dir.write(
      "p.yaml", "plugin: policy\nmodel: fixed.safetensors\nroute_defer_repricing: true\n");
  expect_refused<nn::ModelFileError>(refused, {"fixed.safetensors", "route_defer_repricing"});
  const auto bad = dir.write(
      "bad.yaml", "plugin: policy\nmodel: learned.safetensors\nroute_defer_repricing: 1\n");
  expect_refused<config::ConfigError>(bad, {"bad.yaml: route_defer_repricing"});
  EXPECT_FALSE(PolicyPlanner(path, true, 1).spec().route.defer_repricing);
  PolicyOptions defer;
  defer.route_defer_repricing = true;
  const PolicyPlanner deferred(path, true, 1, defer);
  EXPECT_TRUE(deferred.spec().route.defer_repricing);
  EXPECT_EQ(to_json(deferred.spec()).at("route_defer_repricing"), true);
  EXPECT_EQ(observation_spec_from_json(to_json(deferred.spec())), deferred.spec());
  EXPECT_FALSE(to_json(PolicyPlanner(path, true, 1).spec()).contains("route_defer_repricing"));
  // The chart's land a wall: nothing is learned, so nothing is deferred.
  PolicyOptions wall = defer;
  wall.route_unseen_land_cost = 0.0;
  EXPECT_THROW(PolicyPlanner(path, true, 1, wall), nn::ModelFileError);
  auto j = to_json(make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), fixed));
  j["route_defer_repricing"] = true;
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
  MemoryConfig deferred_fixed = fixed;
  deferred_fixed.route.defer_repricing = true;
  EXPECT_THROW(
      make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), deferred_fixed),
      std::invalid_argument);
}

// Per-landmass prices (planning::RouteCosts::landmass_prior_cells) need a route that learns
// its price: for any other model the config is refused naming the model and key. Given, the
// count replaces the model's and goes into the spec, which reads back the same; a spec or a
// memory config pricing landmasses with nothing learned is refused.
TEST(PolicyPlanner, TheConfigsLandmassPricesNeedALearnedRouteCost) {
  TempDir dir;
  const auto grid = open_grid();
  const auto [fixed, learned, path] = write_priced_models(dir, *grid);
  const auto refused = dir.write(
      "p.yaml",
      "plugin: policy\nmodel: fixed.safetensors\nroute_unseen_land_landmass_prior_cells: 2\n");
  expect_refused<nn::ModelFileError>(
      refused, {"fixed.safetensors", "route_unseen_land_landmass_prior_cells"});
  const auto bad = dir.write(
      "bad.yaml",
      "plugin: policy\nmodel: learned.safetensors\nroute_unseen_land_landmass_prior_cells: 0.5\n");
  expect_refused<config::ConfigError>(bad, {"bad.yaml: route_unseen_land_landmass_prior_cells"});
  EXPECT_EQ(PolicyPlanner(path, true, 1).spec().route.landmass_prior_cells, 0.0);
  PolicyOptions per_landmass;
  per_landmass.route_unseen_land_landmass_prior_cells = 2.0;
  const PolicyPlanner planner(path, true, 1, per_landmass);
  EXPECT_EQ(planner.spec().route.landmass_prior_cells, 2.0);
  EXPECT_EQ(to_json(planner.spec()).at("route_unseen_land_landmass_prior_cells"), 2.0);
  EXPECT_EQ(observation_spec_from_json(to_json(planner.spec())), planner.spec());
  EXPECT_FALSE(to_json(PolicyPlanner(path, true, 1).spec())
                   .contains("route_unseen_land_landmass_prior_cells"));
  auto j = to_json(make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), fixed));
  j["route_unseen_land_landmass_prior_cells"] = 2.0;
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
  MemoryConfig landmass_fixed = fixed;
  landmass_fixed.route.landmass_prior_cells = 2.0;
  EXPECT_THROW(
      make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), landmass_fixed),
      std::invalid_argument);
}

// The config's cost replaces the model's for the route, and the route then crosses the
// chart's land where the way round is long (the strait of the D* Lite test).
TEST(PolicyPlanner, TheConfigsRouteCostReplacesTheModelsAndShapesTheRoute) {
  TempDir dir;
  const int w = 21, h = 15;
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 14; ++y) occ[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  const auto chart = std::make_shared<const core::Grid>(w, h, 100.0, occ);
  MemoryConfig guided;
  guided.guided = true;
  const auto spec =
      make_observation_spec(ObservationMode::kBelief, true, *chart, radar(150), guided);
  write_model(dir, spec, 0, "g.safetensors");
  auto route_through_wall = [&](const std::string& extra) {
    const auto cfg = dir.write("g.yaml", "plugin: policy\nmodel: g.safetensors\n" + extra);
    auto planner = planning::make_planner(cfg.string(), std::nullopt);
    planner->set_environment(chart, radar(150));
    EXPECT_TRUE(planner->begin_episode({2, 2}, {18, 2}).ok());
    core::Episode env(chart, radar(150));
    env.reset({2, 2}, {18, 2});
    planner->next_action(env.observation());
    const auto route = planner->current_route();
    return std::any_of(route.begin(), route.end(),
                       [](core::Cell c) { return c.x == 10 && c.y < 14; });
  };
  register_policy_planner();
  EXPECT_FALSE(route_through_wall(""));
  EXPECT_TRUE(route_through_wall("route_unseen_land_cost: 8\n"));
  EXPECT_FALSE(route_through_wall("route_unseen_land_cost: 0\n"));
}

// A deterministic policy can fall into a cycle its memory does not break. This one prefers
// east, then west: at a wall the shield turns it west, and one cell west east is free again,
// so it goes back and forth until the step limit. With revisit_limit the route takes the
// cells visited more than the limit, and the USV goes round the wall to the goal.
TEST(PolicyPlanner, TheRevisitLimitHandsACycleToTheRoute) {
  TempDir dir;
  const int w = 21, h = 16;
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 14; ++y) occ[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  const auto chart = std::make_shared<const core::Grid>(w, h, 100.0, occ);
  core::EpisodeConfig episode = radar(150);
  episode.step_limit = 400;
  MemoryConfig guided;
  guided.guided = true;
  const auto spec = make_observation_spec(ObservationMode::kBelief, true, *chart, episode, guided);
  const auto path =
      write_model_with_biases(dir, spec, {{core::Action::kEast, 5.0f}, {core::Action::kWest, 4.0f}},
                              "east_then_west.safetensors");

  auto run = [&](int revisit_limit, int* takeovers, double route_margin = 0.0) {
    PolicyOptions options;
    options.shield = true;
    options.revisit_limit = revisit_limit;
    options.route_margin = route_margin;
    PolicyPlanner planner(path, true, 1, options);
    planner.set_environment(chart, episode);
    core::Episode env(chart, episode);
    env.reset({9, 2}, {18, 2});
    EXPECT_TRUE(planner.begin_episode({9, 2}, {18, 2}).ok());
    while (!env.done()) env.step(planner.next_action(env.observation()));
    *takeovers = planner.route_takeovers();
    return env.outcome();
  };
  int takeovers = 0;
  EXPECT_EQ(run(0, &takeovers), core::Outcome::kTimeout);
  EXPECT_EQ(takeovers, 0);
  EXPECT_EQ(run(2, &takeovers), core::Outcome::kGoal);
  EXPECT_GT(takeovers, 0);
  // A route margin above the biases (east 5 nats above the route's move) follows the route
  // from the first move; one below them leaves the network's cycle as it was.
  EXPECT_EQ(run(0, &takeovers, 10.0), core::Outcome::kGoal);
  EXPECT_GT(takeovers, 0);
  EXPECT_EQ(run(0, &takeovers, 1.0), core::Outcome::kTimeout);
}

// With route_tie_tolerance 0 the network chooses only among the route's equally short moves:
// the policy that cycles east and west at a wall (above) then sails a shortest route round
// it on the known chart, whatever it prefers; with a tolerance wider than any detour it
// is the network again, and cycles.
TEST(PolicyPlanner, ARouteTieToleranceOfZeroKeepsTheNetworkToTheRoutesShortestMoves) {
  TempDir dir;
  const int w = 21, h = 16;
  std::vector<std::int8_t> occ(static_cast<std::size_t>(w * h), core::kFree);
  for (int y = 0; y < 14; ++y) occ[static_cast<std::size_t>(y * w + 10)] = core::kOccupied;
  const auto chart = std::make_shared<const core::Grid>(w, h, 100.0, occ);
  core::EpisodeConfig episode = radar(150);
  episode.step_limit = 400;
  MemoryConfig guided;
  guided.guided = true;
  const auto spec = make_observation_spec(ObservationMode::kBelief, true, *chart, episode, guided);
  const auto path =
      write_model_with_biases(dir, spec, {{core::Action::kEast, 5.0f}, {core::Action::kWest, 4.0f}},
                              "east_then_west.safetensors");
  const core::Cell start{9, 2}, goal{18, 2};
  auto run = [&](double tolerance, double* length_m) {
    PolicyOptions options;
    options.shield = true;
    options.route_tie_tolerance = tolerance;
    PolicyPlanner planner(path, true, 1, options);
    planner.set_environment(chart, episode);
    core::Episode env(chart, episode);
    env.reset(start, goal);
    EXPECT_TRUE(planner.begin_episode(start, goal).ok());
    while (!env.done()) env.step(planner.next_action(env.observation()));
    *length_m = env.path_length_m();
    return env.outcome();
  };
  const auto shortest = planning::shortest_path(*chart, episode.motion, start, goal, 1.0);
  ASSERT_TRUE(shortest);
  double length = 0.0;
  EXPECT_EQ(run(0.0, &length), core::Outcome::kGoal);
  EXPECT_NEAR(length, shortest->length_m, 1e-6);
  EXPECT_EQ(run(1e6, &length), core::Outcome::kTimeout);
}

// route_tie_break: goal_bearing changes which of the equally short routes the route channel
// shows, not its length: on open water it keeps near the straight line to the goal.
TEST(PolicyPlanner, TheRouteTieBreakChoosesAmongEquallyShortRoutes) {
  TempDir dir;
  const auto chart =
      std::make_shared<const core::Grid>(30, 30, 100.0, std::vector<std::int8_t>(900, core::kFree));
  MemoryConfig guided;
  guided.guided = true;
  const auto spec =
      make_observation_spec(ObservationMode::kBelief, true, *chart, radar(150), guided);
  const auto path = write_model(dir, spec, 0, "g.safetensors");
  const core::Cell start{2, 3}, goal{26, 11};
  auto route_of = [&](std::optional<planning::TieBreak> tie) {
    PolicyOptions options;
    options.route_tie_break = tie;
    PolicyPlanner planner(path, true, 1, options);
    planner.set_environment(chart, radar(150));
    EXPECT_TRUE(planner.begin_episode(start, goal).ok());
    core::Episode env(chart, radar(150));
    env.reset(start, goal);
    planner.next_action(env.observation());
    return planner.current_route();
  };
  auto length = [](const std::vector<core::Cell>& r) {
    double l = 0.0;
    for (std::size_t i = 1; i < r.size(); ++i)
      l += std::hypot(double(r[i].x - r[i - 1].x), double(r[i].y - r[i - 1].y));
    return l;
  };
  auto widest_gap = [&](const std::vector<core::Cell>& r) {
    const double dx = goal.x - start.x, dy = goal.y - start.y;
    double widest = 0.0;
    for (const core::Cell c : r)
      widest = std::max(widest,
                        std::abs(dy * (c.x - start.x) - dx * (c.y - start.y)) / std::hypot(dx, dy));
    return widest;
  };
  const auto by_index = route_of(planning::TieBreak::kActionOrder);
  const auto by_bearing = route_of(planning::TieBreak::kGoalBearing);
  // Absent, the model's own: action order for a model trained so, the goal bearing for one
  // whose training config set it (ObservationSpec::route_tie_break).
  EXPECT_EQ(route_of(std::nullopt), by_index);
  auto bearing_spec = spec;
  bearing_spec.route_tie_break = planning::TieBreak::kGoalBearing;
  const auto trained_so = write_model(dir, bearing_spec, 0, "g_bearing.safetensors");
  {
    PolicyPlanner planner(trained_so, true, 1);
    planner.set_environment(chart, radar(150));
    EXPECT_TRUE(planner.begin_episode(start, goal).ok());
    core::Episode env(chart, radar(150));
    env.reset(start, goal);
    planner.next_action(env.observation());
    EXPECT_EQ(planner.current_route(), by_bearing);
  }
  ASSERT_EQ(by_index.back(), goal);
  ASSERT_EQ(by_bearing.back(), goal);
  EXPECT_NEAR(length(by_index), length(by_bearing), 1e-9);
  EXPECT_LT(widest_gap(by_bearing), 2.0);
  EXPECT_GT(widest_gap(by_index), 4.0);
  register_policy_planner();
  const auto bad =
      dir.write("b.yaml", "plugin: policy\nmodel: g.safetensors\nroute_tie_break: left\n");
  expect_refused<config::ConfigError>(bad, {"b.yaml: route_tie_break"});
  write_model(dir, make_observation_spec(ObservationMode::kEgocentric, true, *chart, radar(150)), 0,
              "ego.safetensors");
  expect_refused<nn::ModelFileError>(
      dir.write("e.yaml",
                "plugin: policy\nmodel: ego.safetensors\nroute_tie_break: goal_bearing\n"),
      {"ego.safetensors", "route_tie_break"});
}

// The tolerance needs a route and argmax moves, and cannot be negative.
TEST(PolicyPlanner, RefusesARouteTieToleranceWithoutARouteOnSampledMovesOrBelowZero) {
  TempDir dir;
  const auto grid = open_grid();
  register_policy_planner();
  const auto route_model = write_models_without_and_with_a_route(dir, *grid);
  expect_refused<nn::ModelFileError>(
      dir.write("p.yaml", "plugin: policy\nmodel: ego.safetensors\nroute_tie_tolerance: 0\n"),
      {"ego.safetensors", "route_tie_tolerance"});
  for (const std::string bad : {"-1", "nan", "1e9", "abc"}) {
    expect_refused<config::ConfigError>(
        dir.write("q.yaml",
                  "plugin: policy\nmodel: guided.safetensors\nroute_tie_tolerance: " + bad + "\n"),
        {"q.yaml", "route_tie_tolerance"});
  }
  PolicyOptions sampled;
  sampled.route_tie_tolerance = 0.0;
  EXPECT_THROW(PolicyPlanner(route_model, false, 1, sampled), std::invalid_argument);
  EXPECT_NO_THROW(PolicyPlanner(route_model, true, 1, sampled));
}

// The margin needs a route, argmax moves, and cannot be negative.
TEST(PolicyPlanner, RefusesARouteMarginWithoutARouteOnSampledMovesOrBelowZero) {
  TempDir dir;
  const auto grid = open_grid();
  register_policy_planner();
  const auto route_model = write_models_without_and_with_a_route(dir, *grid);
  expect_refused<nn::ModelFileError>(
      dir.write("p.yaml", "plugin: policy\nmodel: ego.safetensors\nroute_margin: 2\n"),
      {"ego.safetensors", "route_margin"});
  expect_refused<config::ConfigError>(
      dir.write("q.yaml", "plugin: policy\nmodel: guided.safetensors\nroute_margin: -1\n"),
      {"q.yaml", "route_margin"});
  PolicyOptions sampled;
  sampled.route_margin = 2.0;
  EXPECT_THROW(PolicyPlanner(route_model, false, 1, sampled), std::invalid_argument);
  EXPECT_NO_THROW(PolicyPlanner(route_model, true, 1, sampled));
}

// The limit needs a route to hand a cell to, and cannot be negative.
TEST(PolicyPlanner, RefusesARevisitLimitWithoutARouteOrBelowZero) {
  TempDir dir;
  const auto grid = open_grid();
  register_policy_planner();
  write_model(dir, make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100)), 0,
              "ego.safetensors");
  const auto cfg =
      dir.write("p.yaml", "plugin: policy\nmodel: ego.safetensors\nrevisit_limit: 3\n");
  expect_refused<nn::ModelFileError>(cfg, {"ego.safetensors", "revisit_limit"});
  const auto neg =
      dir.write("n.yaml", "plugin: policy\nmodel: ego.safetensors\nrevisit_limit: -1\n");
  expect_refused<config::ConfigError>(neg, {"n.yaml: revisit_limit"});
}

// An ensemble averages its members' outputs with the model's: 5 for north from the model and
// 7 for north-west from the member make north-west the argmax (2.5 against 3.5).
TEST(PolicyPlanner, AnEnsembleAveragesTheOutputsOfItsModels) {
  TempDir dir;
  const auto grid = open_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100));
  write_model(dir, spec, static_cast<int>(core::Action::kNorth), "a.safetensors");
  write_model_with_biases(dir, spec, {{core::Action::kNorthWest, 7.0f}}, "b.safetensors");
  register_policy_planner();
  auto first_move = [&](const std::string& body) {
    const auto cfg = dir.write("e.yaml", "plugin: policy\nmodel: a.safetensors\n" + body);
    auto planner = planning::make_planner(cfg.string(), std::nullopt);
    planner->set_environment(grid, radar(100));
    core::Episode env(grid, radar(100));
    env.reset({2, 2}, {6, 6});
    EXPECT_TRUE(planner->begin_episode({2, 2}, {6, 6}).ok());
    return planner->next_action(env.observation());
  };
  EXPECT_EQ(first_move(""), core::Action::kNorth);
  EXPECT_EQ(first_move("ensemble: [b.safetensors]\n"), core::Action::kNorthWest);
}

// Members must see what the model sees: one memory and route serve them all.
TEST(PolicyPlanner, RefusesAnEnsembleMemberOfAnotherObservation) {
  TempDir dir;
  const auto grid = open_grid();
  write_model(dir, make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100)), 0,
              "a.safetensors");
  MemoryConfig guided;
  guided.guided = true;
  write_model(dir, make_observation_spec(ObservationMode::kBelief, true, *grid, radar(100), guided),
              0, "other.safetensors");
  register_policy_planner();
  const auto cfg =
      dir.write("e.yaml", "plugin: policy\nmodel: a.safetensors\nensemble: [other.safetensors]\n");
  expect_refused<nn::ModelFileError>(cfg, {"other.safetensors", "another observation"});
  const auto missing =
      dir.write("m.yaml", "plugin: policy\nmodel: a.safetensors\nensemble: [gone.safetensors]\n");
  EXPECT_THROW(planning::make_planner(missing.string(), std::nullopt), nn::ModelFileError);
}

TEST(PolicyPlanner, ReportsAMissingModelFile) {
  try {
    PolicyPlanner planner("/nonexistent/model.safetensors", true, 1);
    FAIL() << "no error";
  } catch (const nn::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.safetensors"), std::string::npos)
        << e.what();
  }
}

TEST(PolicyPlanner, ReportsATruncatedModelFile) {
  TempDir dir;
  const auto spec =
      make_observation_spec(ObservationMode::kEgocentric, true, *open_grid(), radar(100));
  const auto path = write_model(dir, spec);
  const auto bytes = test::read_bytes(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 10);
  EXPECT_THROW(PolicyPlanner(path, true, 1), nn::ModelFileError);
}

TEST(PolicyPlanner, ReportsACorruptHeader) {
  TempDir dir;
  const auto spec =
      make_observation_spec(ObservationMode::kEgocentric, true, *open_grid(), radar(100));
  const auto path = write_model(dir, spec);
  auto bytes = test::read_bytes(path);
  bytes[9] = '#';  // inside the JSON header
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_THROW(PolicyPlanner(path, true, 1), nn::ModelFileError);
}

TEST(PolicyPlanner, ReportsAModelWithoutAnObservationSpec) {
  TempDir dir;
  nn::Rng rng(1);
  nn::Network actor(actor_architecture({{}, {8}, nn::Activation::tanh},
                                       make_observation_spec(ObservationMode::kPaper, false,
                                                             *open_grid(), radar(100))),
                    rng);
  const auto path = (dir.path() / "bare.safetensors").string();
  nn::save_networks(path, {{"actor", &actor}});
  try {
    PolicyPlanner planner(path, true, 1);
    FAIL() << "no error";
  } catch (const nn::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("observation_spec"), std::string::npos) << e.what();
  }
}

TEST(PolicyPlanner, ReportsARadarSizeTheModelWasNotTrainedFor) {
  TempDir dir;
  const auto grid = open_grid();
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar(100));
  PolicyPlanner planner(write_model(dir, spec), true, 1);
  try {
    planner.set_environment(grid, radar(300));
    FAIL() << "no error";
  } catch (const ObservationSpecError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("model.safetensors"), std::string::npos) << msg;
    EXPECT_NE(msg.find("half size 3"), std::string::npos) << msg;
  }
}

TEST(PolicyPlanner, ReportsAPaperModelOnAChartOfAnotherSize) {
  TempDir dir;
  const auto spec = make_observation_spec(ObservationMode::kPaper, true, *open_grid(), radar(100));
  PolicyPlanner planner(write_model(dir, spec), true, 1);
  EXPECT_THROW(planner.set_environment(open_grid(9, 8), radar(100)), ObservationSpecError);
}

TEST(ShippedModel, ReachesTheGoalOfExperimentOneThroughItsPlannerConfig) {
  register_policy_planner();
  const std::string root = USV_SOURCE_DIR;
  auto planner = planning::make_planner(root + "/config/planners/cnn_ppo.yaml", std::nullopt);
  const auto scenario =
      scenario::load_scenario(root + "/config/experiments/exp1_zhoushan_fixed.yaml");
  const auto chart = chart_io::load_chart(scenario.chart_path);
  eval::EvaluationOptions options;
  options.episodes = 1;
  const auto report = eval::run_evaluation(std::make_shared<const core::Grid>(chart.grid),
                                           chart.name, scenario, *planner, options);
  EXPECT_EQ(report.episodes[0].outcome, core::Outcome::kGoal);
}

// Every planner config the project ships loads: its keys, its model files (an ensemble's
// members too) and their observations agree. A config of a model that a documented command
// trains into runs/ (not shipped) may name a file that is not there yet.
TEST(ShippedPlannerConfigs, EveryOneLoads) {
  register_policy_planner();
  const std::filesystem::path dir = std::filesystem::path(USV_SOURCE_DIR) / "config/planners";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      planning::make_planner(entry.path().string(), std::nullopt);
      ++loaded;
    } catch (const nn::ModelFileError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("/runs/") != std::string::npos &&
                  what.find("does not exist") != std::string::npos)
          << entry.path() << ": " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
  }
  EXPECT_GE(loaded, 10);
}

// The README compares the guided generalist with D* Lite on the same route, the "learning the
// chart's trust" yardstick: the shipped configs must keep pricing the route alike (the guided
// one also reprices after the move, which changes when, not what).
TEST(ShippedPlannerConfigs, TheGuidedGeneralistsRouteIsTheLearnedChartYardsticks) {
  register_policy_planner();
  const std::string dir = std::string(USV_SOURCE_DIR) + "/config/planners/";
  const auto guided = planning::make_planner(dir + "generalist_guided.yaml", std::nullopt);
  const auto yardstick =
      planning::make_planner(dir + "dstar_lite_learned_chart.yaml", std::nullopt);
  const auto* policy = dynamic_cast<const PolicyPlanner*>(guided.get());
  const auto* dstar = dynamic_cast<const planning::DStarLitePlanner*>(yardstick.get());
  ASSERT_NE(policy, nullptr);
  ASSERT_NE(dstar, nullptr);
  planning::RouteCosts route = policy->spec().route;
  EXPECT_TRUE(route.defer_repricing);
  route.defer_repricing = false;
  EXPECT_EQ(route, dstar->costs());
  EXPECT_TRUE(route.learns_unseen_land());
}

}  // namespace
}  // namespace usv::rl
