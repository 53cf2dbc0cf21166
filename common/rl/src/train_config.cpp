#include "usv/rl/train_config.hpp"

#include <algorithm>

#include "usv/config/param_table.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/planning/dstar_lite.hpp"

namespace usv::rl {

std::vector<std::string> known_algorithms() { return {"dqn", "ppo", "sac"}; }

namespace {

using config::ConfigNode;
using config::ParamTable;
using config::Range;

ParamTable<PpoConfig> ppo_params() {
  ParamTable<PpoConfig> t;
  t.add("n_envs", &PpoConfig::n_envs, "parallel envs; batch = n_envs * n_steps", Range::positive())
      .add("n_steps", &PpoConfig::n_steps, "steps per env per rollout (Table 2: 10 x 150)",
           Range::positive())
      .add("epochs", &PpoConfig::epochs, "passes over each batch", Range::positive())
      .add("minibatches", &PpoConfig::minibatches, "minibatches per epoch", Range::positive())
      .add("gamma", &PpoConfig::gamma, "discount (Table 2)", Range::between(0, 1))
      .add("gae_lambda", &PpoConfig::gae_lambda, "GAE lambda", Range::between(0, 1))
      .add("clip", &PpoConfig::clip, "PPO clip range (Table 2)", Range::positive())
      .add("entropy_coef", &PpoConfig::entropy_coef, "entropy bonus weight")
      .add("value_coef", &PpoConfig::value_coef, "critic loss weight (CleanRL's vf_coef)",
           Range::positive())
      .add("max_grad_norm", &PpoConfig::max_grad_norm, "global norm clip, per network",
           Range::positive())
      .add("actor_lr", &PpoConfig::actor_lr, "actor Adam step size (Table 2)", Range::positive())
      .add("critic_lr", &PpoConfig::critic_lr, "critic Adam step size (Table 2)", Range::positive())
      .add("anneal_lr", &PpoConfig::anneal_lr, "linear decay of both step sizes to 0 over the run")
      .add("normalize_advantages", &PpoConfig::normalize_advantages, "per minibatch, as CleanRL")
      .add("imitation_coef", &PpoConfig::imitation_coef,
           "weight of a cross-entropy term towards the move of a shortest route on the true "
           "chart (which the learner never sees), on the states its rollouts reach; 0: off "
           "(common/rl/README.md, \"Imitating the oracle\")",
           Range::between(0, 100))
      .add("reward_scale", &PpoConfig::reward_scale,
           "the learner sees reward x reward_scale (logs and returns stay unscaled)",
           Range::positive())
      .add("route_ties", &PpoConfig::route_ties,
           "guided belief models: sample and learn only among the moves the route finds "
           "equally short (the policy planner's route_tie_tolerance: 0); false: all moves")
      .written_if([](const PpoConfig& c) { return c.route_ties; })
      .check([](const ConfigNode& n, const PpoConfig& c) {
        if (c.minibatches > c.batch())
          n.fail("minibatches", "more minibatches than samples in a batch");
      });
  return t;
}

// The replay, target and logging keys DQN and SAC share: same names, same checks.
template <class C>
void add_off_policy_params(ParamTable<C>& t) {
  t.add("n_envs", &C::n_envs, "parallel envs; one vec step = n_envs env steps", Range::positive())
      .add("buffer_size", &C::buffer_size, "replay capacity (transitions)", Range::positive())
      .add("learning_starts", &C::learning_starts, "env steps of exploration before learning",
           Range::non_negative())
      .add("batch_size", &C::batch_size, "transitions per gradient step", Range::positive())
      .add("train_frequency", &C::train_frequency, "a gradient step every this many vec steps",
           Range::positive())
      .add("target_update_interval", &C::target_update_interval, "env steps between target updates",
           Range::positive())
      .add("tau", &C::tau, "target update: 1 = copy, < 1 = Polyak", Range::above_up_to(0, 1))
      .add("gamma", &C::gamma, "discount", Range::between(0, 1))
      .add("max_grad_norm", &C::max_grad_norm, "global norm clip", Range::positive())
      .add("log_interval", &C::log_interval, "env steps per metrics.csv row", Range::positive())
      .add("reward_scale", &C::reward_scale, "as ppo.reward_scale", Range::positive());
}

ParamTable<DqnConfig> dqn_params() {
  ParamTable<DqnConfig> t;
  add_off_policy_params(t);
  t.add("learning_rate", &DqnConfig::learning_rate, "Adam step size", Range::positive())
      .add("epsilon_start", &DqnConfig::epsilon_start, "exploration at the start",
           Range::between(0, 1))
      .add("epsilon_end", &DqnConfig::epsilon_end, "exploration after the decay",
           Range::between(0, 1))
      .add("exploration_fraction", &DqnConfig::exploration_fraction,
           "of total_steps, for the linear epsilon decay", Range::between(0, 1))
      .add("double_dqn", &DqnConfig::double_dqn, "the online net picks the target's action")
      .add("huber_delta", &DqnConfig::huber_delta, "Huber loss threshold", Range::positive());
  return t;
}

ParamTable<SacConfig> sac_params() {
  ParamTable<SacConfig> t;
  add_off_policy_params(t);
  t.add("actor_lr", &SacConfig::actor_lr, "actor Adam step size", Range::positive())
      .add("critic_lr", &SacConfig::critic_lr, "critics' Adam step size", Range::positive())
      .add("alpha_lr", &SacConfig::alpha_lr, "temperature Adam step size", Range::positive())
      .add("alpha", &SacConfig::alpha, "initial (autotune) or fixed temperature", Range::positive())
      .add("autotune", &SacConfig::autotune, "learn the temperature")
      .add("target_entropy_scale", &SacConfig::target_entropy_scale,
           "target entropy = scale * log(8)", Range::between(0, 1));
  return t;
}

ParamTable<NetworkConfig> network_params() {
  ParamTable<NetworkConfig> t;
  t.add("conv_channels", &NetworkConfig::conv_channels,
        "3x3 convs on the radar image (no-op without sensing)", Range::positive())
      .add("hidden", &NetworkConfig::hidden, "widths of the dense layers", Range::positive())
      .add_choice("activation", &NetworkConfig::activation,
                  {{"tanh", nn::Activation::tanh}, {"relu", nn::Activation::relu}},
                  "of every hidden layer")
      .add("conv_stride", &NetworkConfig::conv_stride,
           "every conv layer (3x3, padding 1); 2 halves the image per layer", Range::between(1, 2))
      .written_if([](const NetworkConfig& n) { return n.conv_stride != 1; });
  return t;
}

bool belief(const TrainConfig& c) { return c.observation_mode == ObservationMode::kBelief; }

ParamTable<TrainConfig> observation_params() {
  ParamTable<TrainConfig> t;
  const std::string belief_only = "a setting of mode belief only";
  t.add_choice("mode", &TrainConfig::observation_mode,
               {{"paper", ObservationMode::kPaper},
                {"egocentric", ObservationMode::kEgocentric},
                {"belief", ObservationMode::kBelief}},
               "what the network sees (observation.hpp)")
      .add("sensing", &TrainConfig::sensing, "false: no radar image (vanilla PPO)")
      .add_at<int>(
          "crop_radius", [](TrainConfig& c) -> int& { return c.memory.crop_radius; },
          "cells of the belief map around the USV", Range::between(1, 32))
      .only_when(belief, belief_only)
      .add_at<bool>(
          "guided", [](TrainConfig& c) -> bool& { return c.memory.guided; },
          "adds the planned route on the belief map")
      .only_when(belief, belief_only)
      .add_at<int>(
          "route_lookahead", [](TrainConfig& c) -> int& { return c.memory.route_lookahead; },
          "route cells ahead (guided)", Range::positive())
      .only_when(belief, belief_only)
      .add_at<int>(
          "coarse_scale", [](TrainConfig& c) -> int& { return c.memory.coarse_scale; },
          "cells per block of a coarse whole-chart view", Range::between(2, 16).or_off(0))
      .only_when(belief, belief_only)
      .add_at<bool>(
          "chart_prior", [](TrainConfig& c) -> bool& { return c.memory.chart_prior; },
          "false: the memory starts all unknown, the chart is never read (radar and memory "
          "only)")
      .only_when(belief, belief_only)
      .written_if([](const TrainConfig& c) { return !c.memory.chart_prior; })
      .add_at<double>(
          "route_unseen_land_cost",
          [](TrainConfig& c) -> double& { return c.memory.route.unseen_land; },
          "guided: the route may cross charted land no scan has shown at this cost per cell; 0 "
          "plans round it (planning::RouteCosts)",
          planning::RouteCosts::unseen_land_range())
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if([](const TrainConfig& c) { return c.memory.route.unseen_land != 0.0; })
      .add_at<double>(
          "route_unseen_land_prior_cells",
          [](TrainConfig& c) -> double& { return c.memory.route.unseen_land_prior_cells; },
          "guided, with route_unseen_land_cost: learn that cost from the episode's scans, the "
          "configured one the prior weighing as this many cells; 0 keeps it fixed "
          "(planning::RouteCosts)",
          planning::RouteCosts::prior_cells_range())
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if(
          [](const TrainConfig& c) { return c.memory.route.unseen_land_prior_cells != 0.0; })
      .add_at<double>(
          "route_unseen_land_landmass_prior_cells",
          [](TrainConfig& c) -> double& { return c.memory.route.landmass_prior_cells; },
          "guided, with route_unseen_land_prior_cells: each landmass learns its own cost from "
          "what the scans show of it, the chart-wide one its prior weighing as this many cells; "
          "0 learns one chart-wide (planning::RouteCosts)",
          planning::RouteCosts::landmass_prior_cells_range())
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if([](const TrainConfig& c) { return c.memory.route.landmass_prior_cells != 0.0; })
      .add_at<double>(
          "route_unknown_cost", [](TrainConfig& c) -> double& { return c.memory.route.unknown; },
          "guided: the route's cost per cell of a cell neither the chart nor a scan has shown; 1 "
          "assumes it free like water (planning::RouteCosts)",
          planning::RouteCosts::unknown_range())
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if([](const TrainConfig& c) { return c.memory.route.unknown != 1.0; })
      .add_at<bool>(
          "route_defer_repricing",
          [](TrainConfig& c) -> bool& { return c.memory.route.defer_repricing; },
          "guided, with route_unseen_land_prior_cells: what a scan shows of the chart's land "
          "reprices the route from the next scan on (planning::RouteCosts::defer_repricing)")
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if([](const TrainConfig& c) { return c.memory.route.defer_repricing; })
      .add_choice("route_tie_break", &TrainConfig::route_tie_break,
                  {{"action_order", planning::TieBreak::kActionOrder},
                   {"goal_bearing", planning::TieBreak::kGoalBearing}},
                  "guided: how the route the network is shown chooses among its equally short "
                  "moves, as dstar_lite's tie_break; recorded in the model, the policy planner's "
                  "default")
      .only_when([](const TrainConfig& c) { return belief(c) && c.memory.guided; },
                 "only for guided belief models (it is the route's)")
      .written_if([](const TrainConfig& c) {
        return c.route_tie_break != planning::TieBreak::kActionOrder;
      })
      .check([](const ConfigNode& n, const TrainConfig& c) {
        if (belief(c) && !c.sensing)
          n.fail("sensing", "mode belief builds its map from the radar: sensing must be true");
      });
  return t;
}

nlohmann::json knowledge_json(const knowledge::KnowledgeConfig& k) {
  const auto& p = k.perturbations;
  return {{"mode", knowledge::to_string(k.mode)},
          {"seed", k.seed},
          {"phantom_land", p.phantom_land},
          {"phantom_radius_cells", p.phantom_radius_cells},
          {"uncharted_islands", p.uncharted_islands},
          {"max_island_cells", p.max_island_cells},
          {"uncharted_rocks", p.uncharted_rocks},
          {"rock_max_cells", p.rock_max_cells},
          {"coastline_shift_cells", p.coastline_shift_cells},
          {"unknown_regions", p.unknown_regions},
          {"unknown_radius_cells", p.unknown_radius_cells}};
}
nlohmann::json archipelago_json(const archipelago::ArchipelagoConfig& a) {
  return {{"width", a.width},
          {"height", a.height},
          {"resolution_m", a.resolution_m},
          {"land_share", a.land_share},
          {"feature_cells", a.feature_cells},
          {"channels", a.channels},
          {"bays", a.bays},
          {"rocks", a.rocks},
          {"land_border", a.land_border}};
}

ParamTable<GeneratedCharts> generated_params() {
  ParamTable<GeneratedCharts> t;
  t.add("count", &GeneratedCharts::count, "charts, seeds seed, seed+1, ... (usv/archipelago)",
        Range::between(0, 1000))
      .add("seed", &GeneratedCharts::seed, "seed of the first chart")
      .custom(
          "chart", "mapping", "(archipelago defaults)",
          [](const ConfigNode& n, const std::string& key, GeneratedCharts& g) {
            g.chart = archipelago::read_archipelago_config(n.child(key));
          },
          [](const GeneratedCharts& g) { return archipelago_json(g.chart); },
          "archipelago settings: width, height, resolution_m, land_share, ...");
  return t;
}

ParamTable<TrainConfig> make_train_params() {
  auto is = [](const char* algorithm) {
    return [algorithm](const TrainConfig& c) { return c.algorithm == algorithm; };
  };
  std::vector<std::pair<std::string, std::string>> algorithms;
  for (const auto& a : known_algorithms()) algorithms.emplace_back(a, a);
  ParamTable<ConvergenceConfig> convergence;
  convergence
      .add("window", &ConvergenceConfig::window, "episodes in the moving average of return",
           Range::positive())
      .add("band", &ConvergenceConfig::band,
           "half-width, as a fraction of the moving average's range", Range::positive());
  ParamTable<RewardShaping> shaping;
  shaping
      .add("geodesic_per_cell", &RewardShaping::geodesic_per_cell,
           "potential-based shaping on the true geodesic distance; 0: off", Range::between(0, 100))
      .add("path_length_per_cell", &RewardShaping::path_length_per_cell,
           "cost per cell sailed (sqrt 2 for a diagonal move), so the shorter path in metres "
           "pays more; 0: off",
           Range::between(0, 100));

  ParamTable<TrainConfig> t;
  t.add_choice("algorithm", &TrainConfig::algorithm, algorithms,
               "ppo (CNN-PPO with sensing, vanilla PPO without) | dqn | sac (discrete)")
      .required()
      .add("scenario", &TrainConfig::scenario_path,
           "chart, rules, rewards, start/goal (relative to this file)")
      .required()
      .add("seed", &TrainConfig::seed, "the one seeding point (networks, envs, sampling)")
      .add("total_steps", &TrainConfig::total_steps, "env steps over all envs",
           Range::between(1, static_cast<double>(kMaxTotalSteps)))
      .add("init_from", &TrainConfig::init_from,
           "start from this model's networks (PPO: actor and critic, fresh optimisers; the "
           "model's observation must be this config's), relative to this file")
      .written_if([](const TrainConfig& c) { return !c.init_from.empty(); })
      .add("threads", &TrainConfig::threads,
           "PPO's update runs actor and critic on a thread each (same bytes with 1 or 2)",
           Range::between(1, 2))
      .group("observation", observation_params(), "what the network sees")
      .section("network", &TrainConfig::network, network_params(), "layer sizes")
      .section("shaping", &TrainConfig::shaping, shaping, "reward shaping")
      .written_if([](const TrainConfig& c) {
        return c.shaping.geodesic_per_cell != 0.0 || c.shaping.path_length_per_cell != 0.0;
      })
      .custom(
          "knowledge", "list", "(the scenario's knowledge block)",
          [](const ConfigNode& n, const std::string& key, TrainConfig& c) {
            for (const auto& k : n.elements(key))
              c.knowledge.push_back(knowledge::read_knowledge_config(k));
            if (c.knowledge.empty())
              n.fail(key, "must list at least one knowledge block ({mode: known}, ...)");
          },
          [](const TrainConfig& c) {
            nlohmann::json j = nlohmann::json::array();
            for (const auto& k : c.knowledge) j.push_back(knowledge_json(k));
            return j;
          },
          "training worlds: every chart once per entry ({mode: known|partial|unknown, ...})")
      .written_if([](const TrainConfig& c) { return !c.knowledge.empty(); })
      .section("generated", &TrainConfig::generated, generated_params(),
               "procedural archipelagos added to the scenario's charts")
      .written_if([](const TrainConfig& c) { return c.generated.count > 0; })
      // A model records the settings of the learner that trained it, not the others'.
      .section("ppo", &TrainConfig::ppo, ppo_params(), "algorithm ppo")
      .written_if(is("ppo"))
      .section("dqn", &TrainConfig::dqn, dqn_params(), "algorithm dqn")
      .written_if(is("dqn"))
      .section("sac", &TrainConfig::sac, sac_params(), "algorithm sac")
      .written_if(is("sac"))
      .section("convergence", &TrainConfig::convergence, convergence,
               "when a run counts as converged (summary.hpp)");
  return t;
}

}  // namespace

const config::ParamTable<TrainConfig>& train_config_params() {
  static const config::ParamTable<TrainConfig> table = make_train_params();
  return table;
}

TrainConfig load_train_config(const std::filesystem::path& path) {
  return read_train_config(config::ConfigNode::load_file(path));
}

TrainConfig read_train_config(const config::ConfigNode& node) {
  if (!node.is_map()) node.fail("", "a training config must be a mapping");
  TrainConfig c;
  c.file = node.file();
  train_config_params().read(node, c);
  if (c.ppo.route_ties && !(belief(c) && c.memory.guided))
    node.child("ppo").fail("route_ties", "only for guided belief models (it is the route's)");
  c.scenario = scenario::load_scenario(c.scenario_path);
  return c;
}

nlohmann::json to_json(const TrainConfig& c) {
  // Keys newer than the shipped models are written only when they are set (written_if),
  // so a config without them gives the same model bytes as before they existed.
  nlohmann::json j = train_config_params().to_json(c);
  j["file"] = c.file;
  return j;
}

ObservationSpec model_observation_spec(const std::filesystem::path& model) {
  return observation_spec_of(nn::load_safetensors(model.string()), model.string());
}

ObservationSpec observation_spec_for(const TrainConfig& config, const core::Grid& grid) {
  ObservationSpec spec = make_observation_spec(config.observation_mode, config.sensing, grid,
                                               config.scenario.episode, config.memory);
  spec.route_tie_break = config.route_tie_break;  // the key is refused without a guided model
  if (config.init_from.empty()) return spec;
  // Continued training keeps the inputs as the model learnt them: on another chart the
  // paper observation's chart size and distance scale stay the model's, as they do when
  // the policy planner runs it there. Everything else must match.
  ObservationSpec model = model_observation_spec(config.init_from);
  // chart_prior and the route's settings are no network inputs: this config's stand.
  model = with_input_free_settings_of(model, spec);
  auto layout = [](const ObservationSpec& s) {
    nlohmann::json j = to_json(s);
    for (const char* k : {"chart_width", "chart_height", "distance_scale_cells"}) j.erase(k);
    return j;
  };
  if (layout(model) != layout(spec)) {
    throw nn::ModelFileError(config.init_from.string(), "the model sees " + to_json(model).dump() +
                                                            ", this config's observation is " +
                                                            to_json(spec).dump());
  }
  return model;
}

}  // namespace usv::rl
