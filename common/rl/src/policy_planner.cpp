#include "usv/rl/policy_planner.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "usv/config/param_table.hpp"
#include "usv/core/rng.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/planning/dstar_lite.hpp"
#include "usv/planning/registry.hpp"

namespace usv::rl {

namespace {
// PPO runs its actor's logits; DQN its Q values (argmax: greedy; sampled: softmax).
std::unique_ptr<nn::Network> load_policy_network(const nn::SafetensorsFile& file,
                                                 const std::string& path,
                                                 const ObservationSpec& spec) {
  const auto net = file.metadata.find("policy_network");
  const std::string network = net == file.metadata.end() ? "actor" : net->second;
  auto actor = std::make_unique<nn::Network>(nn::load_network(file, network));
  const auto& arch = actor->architecture();
  if (arch.observation_dim() != spec.input_dim() || arch.output_dim != core::kActionCount) {
    throw nn::ModelFileError(path, "network '" + network + "' takes " +
                                       std::to_string(arch.observation_dim()) +
                                       " inputs and gives " + std::to_string(arch.output_dim) +
                                       " outputs; the observation spec needs " +
                                       std::to_string(spec.input_dim()) + " inputs and 8 actions");
  }
  return actor;
}
// The config's route settings (PolicyOptions' route_*) over the model's own, each refused
// naming the model when its route could not use it: a setting that could not change the
// route is a mistake in the config, not a no-op.
void override_route(ObservationSpec& spec, const PolicyOptions& options,
                    const std::string& model_path) {
  planning::RouteCosts& route = spec.route;
  const bool guided = spec.memory() && spec.guided;
  const bool on_chart = guided && spec.chart_prior;
  const double cost = options.route_unseen_land_cost.value_or(route.unseen_land);
  if (options.route_unseen_land_prior_cells.value_or(0.0) != 0.0 && (!on_chart || cost == 0.0)) {
    throw nn::ModelFileError(model_path,
                             "route_unseen_land_prior_cells is set, but this model's route does "
                             "not cross charted land (it needs a guided belief model with "
                             "chart_prior true and a route_unseen_land_cost)");
  }
  if (options.route_unseen_land_prior_cells)
    route.unseen_land_prior_cells = *options.route_unseen_land_prior_cells;
  // A model trained to learn its route's cost, run with the chart's land a wall: nothing to learn.
  if (cost == 0.0) route.unseen_land_prior_cells = 0.0;
  if (options.route_unseen_land_cost) {
    if (!on_chart) {
      throw nn::ModelFileError(model_path,
                               "route_unseen_land_cost is set, but this model has no route on the "
                               "chart (it needs a guided belief model with chart_prior true)");
    }
    route.unseen_land = *options.route_unseen_land_cost;
  }
  if (options.route_unknown_cost) {
    if (!guided) {
      throw nn::ModelFileError(model_path,
                               "route_unknown_cost is set, but this model has no route (it "
                               "needs a guided belief model)");
    }
    route.unknown = *options.route_unknown_cost;
  }
  if (options.route_defer_repricing) route.defer_repricing = *options.route_defer_repricing;
  if (options.route_tie_break) {
    if (!guided) {
      throw nn::ModelFileError(model_path,
                               "route_tie_break is set, but this model has no route (it needs a "
                               "guided belief model)");
    }
    spec.route_tie_break = *options.route_tie_break;
  }
  if (options.route_unseen_land_landmass_prior_cells)
    route.landmass_prior_cells = *options.route_unseen_land_landmass_prior_cells;
  // Nothing learned (the cost fixed, or the chart's land a wall): nothing to price per
  // landmass or to reprice, and a config that asks for either is refused.
  if (!route.learns_unseen_land()) {
    const auto refuse_if = [&](bool set, const std::string& key) {
      if (!set) return;
      throw nn::ModelFileError(model_path, key +
                                               " is set, but this model's route does not learn its "
                                               "cost of unseen charted land (set "
                                               "route_unseen_land_prior_cells too)");
    };
    refuse_if(options.route_unseen_land_landmass_prior_cells.value_or(0.0) != 0.0,
              "route_unseen_land_landmass_prior_cells");
    refuse_if(options.route_defer_repricing.value_or(false), "route_defer_repricing");
    route.landmass_prior_cells = 0.0;
    route.defer_repricing = false;
  }
}
}  // namespace

PolicyPlanner::PolicyPlanner(const std::string& model_path, bool deterministic, std::uint64_t seed,
                             const PolicyOptions& options)
    : path_(model_path),
      deterministic_(deterministic),
      seed_(seed),
      shield_(options.shield),
      revisit_limit_(options.revisit_limit),
      route_margin_(options.route_margin),
      route_tie_tolerance_(options.route_tie_tolerance),
      rng_(seed) {
  const nn::SafetensorsFile file = nn::load_safetensors(model_path);
  const ObservationSpec file_spec = observation_spec_of(file, model_path);  // before overrides
  spec_ = file_spec;
  if (revisit_limit_ < 0)  // a config's value is checked where it is read (its file and key)
    throw std::invalid_argument("PolicyPlanner: revisit_limit must be >= 0, got " +
                                std::to_string(revisit_limit_));
  if (revisit_limit_ > 0 && (!spec_.memory() || !spec_.guided)) {
    throw nn::ModelFileError(model_path,
                             "revisit_limit is set, but this model has no route to hand a "
                             "revisited cell to (it needs a guided belief model)");
  }
  if (!(route_margin_ >= 0.0))
    throw std::invalid_argument("PolicyPlanner: route_margin must be >= 0, got " +
                                std::to_string(route_margin_));
  if (route_margin_ > 0.0 && !deterministic_)
    throw std::invalid_argument(
        "PolicyPlanner: route_margin needs deterministic moves (it compares the argmax with "
        "the route's move)");
  if (route_margin_ > 0.0 && (!spec_.memory() || !spec_.guided)) {
    throw nn::ModelFileError(model_path,
                             "route_margin is set, but this model has no route to prefer "
                             "(it needs a guided belief model)");
  }
  if (route_tie_tolerance_ && !deterministic_)
    throw std::invalid_argument(
        "PolicyPlanner: route_tie_tolerance needs deterministic moves (it takes an argmax)");
  if (route_tie_tolerance_ && (!spec_.memory() || !spec_.guided)) {
    throw nn::ModelFileError(model_path,
                             "route_tie_tolerance is set, but this model has no route to "
                             "measure moves by (it needs a guided belief model)");
  }
  override_route(spec_, options, model_path);
  const auto alg = file.metadata.find("algorithm");
  algorithm_ = alg == file.metadata.end() ? "" : alg->second;
  actor_ = load_policy_network(file, model_path, spec_);
  for (const auto& member : options.ensemble) {
    const nn::SafetensorsFile other = nn::load_safetensors(member);
    if (!(observation_spec_of(other, member) == file_spec)) {
      throw nn::ModelFileError(member, "ensemble member sees another observation than " +
                                           model_path + " (its observation_spec differs)");
    }
    ensemble_.push_back(load_policy_network(other, member, spec_));
  }
  input_.resize(spec_.input_dim(), 1);
  encoder_ = std::make_unique<ObservationEncoder>(spec_);
}

void PolicyPlanner::set_environment(std::shared_ptr<const core::Grid> chart,
                                    const core::EpisodeConfig& episode) {
  try {
    check_compatible(spec_, *chart, episode);
  } catch (const ObservationSpecError& e) {
    throw ObservationSpecError("model '" + path_ + "': " + e.what());
  }
  chart_ = std::move(chart);
  rules_ = episode.motion;
  environment_set_ = true;
}

planning::PlanStatus PolicyPlanner::begin_episode(core::Cell start, core::Cell goal) {
  if (!environment_set_) throw std::logic_error("PolicyPlanner: set_environment was not called");
  // Each episode its own sampling stream, so episode k does not depend on earlier ones.
  rng_.seed(core::mix_seed(seed_, episode_count_++));
  route_takeovers_ = 0;
  planning::PlanStatus status =
      planning::check_start_goal(*chart_, start, goal, /*need_water=*/false);
  if (!status.ok()) return status;
  encoder_->begin_episode(*chart_, rules_, start, goal);
  return status;
}

std::vector<core::Cell> PolicyPlanner::current_route() const {
  if (!encoder_ || !chart_) return {};
  return encoder_->route(chart_->width() * chart_->height());
}

nn::Matrix PolicyPlanner::outputs() {
  nn::Matrix out = actor_->forward(input_);
  if (ensemble_.empty()) return out;
  for (const auto& member : ensemble_) out += member->forward(input_);
  out /= static_cast<float>(ensemble_.size() + 1);
  return out;
}

std::optional<core::Action> PolicyPlanner::route_move(const core::Observation& observation) const {
  const auto a = encoder_->route_move(observation.position);
  if (!a || !observation.allowed[static_cast<std::size_t>(*a)]) return std::nullopt;
  return a;
}

std::optional<core::Action> PolicyPlanner::route_move_if_revisited(
    const core::Observation& observation) const {
  if (revisit_limit_ <= 0) return std::nullopt;
  const core::BeliefMap* belief = encoder_->belief();
  // The memory has counted this visit already (encode).
  if (!belief || belief->visits(observation.position) <= revisit_limit_) return std::nullopt;
  return route_move(observation);
}

core::Action PolicyPlanner::argmax_or_route(const nn::Matrix& logits,
                                            const core::Observation& observation) {
  if (route_tie_tolerance_) {
    if (const auto costs = encoder_->route_move_costs(observation.position)) {
      // A move the shield masked (logit -1e9) is no candidate.
      std::array<bool, core::kActionCount> open = observation.allowed;
      for (int i = 0; i < core::kActionCount; ++i)
        open[static_cast<std::size_t>(i)] =
            open[static_cast<std::size_t>(i)] && logits(i, 0) > -1e8f;
      if (const std::uint8_t moves = planning::moves_within(*costs, open, *route_tie_tolerance_)) {
        int best = -1;
        for (int i = 0; i < core::kActionCount; ++i)
          if (((moves >> i) & 1u) != 0 && (best < 0 || logits(i, 0) > logits(best, 0))) best = i;
        return core::action_from_int(best);
      }
    }
  }
  dist_.set_logits(logits);
  const int best = dist_.argmax()[0];
  if (route_margin_ <= 0.0) return core::action_from_int(best);
  // A move the shield masked has a logit of -1e9: never within the margin.
  if (const auto r = route_move(observation);
      r && logits(best, 0) - logits(static_cast<int>(*r), 0) <= route_margin_) {
    if (static_cast<int>(*r) != best) ++route_takeovers_;
    return *r;
  }
  return core::action_from_int(best);
}

core::Action PolicyPlanner::next_action(const core::Observation& observation) {
  if (!environment_set_) throw std::logic_error("PolicyPlanner: set_environment was not called");
  encoder_->encode(observation, input_.data());
  if (const auto route_move = route_move_if_revisited(observation)) {
    ++route_takeovers_;
    return *route_move;
  }
  if (!shield_) {
    if (deterministic_) return argmax_or_route(outputs(), observation);
    dist_.set_logits(outputs());
    return core::action_from_int(dist_.sample(rng_)[0]);
  }
  nn::Matrix logits = outputs();
  bool any_safe = false;
  std::array<bool, core::kActionCount> safe{};
  for (int i = 0; i < core::kActionCount; ++i) {
    safe[static_cast<std::size_t>(i)] =
        observation.allowed[static_cast<std::size_t>(i)] &&
        planning::radar_shows_free(observation.radar, static_cast<core::Action>(i), rules_);
    any_safe = any_safe || safe[static_cast<std::size_t>(i)];
  }
  // With no safe move left the shield steps aside: the policy's own choice stands.
  if (any_safe) {
    for (int i = 0; i < core::kActionCount; ++i)
      if (!safe[static_cast<std::size_t>(i)]) logits(i, 0) = -1e9f;
  }
  if (deterministic_) return argmax_or_route(logits, observation);
  dist_.set_logits(logits);
  return core::action_from_int(dist_.sample(rng_)[0]);
}

namespace {
struct PolicyParams {
  std::filesystem::path model;
  bool deterministic = true;
  std::uint64_t seed = 1;
  bool shield = false;
  int revisit_limit = 0;
  double route_margin = 0.0;
  std::optional<double> route_tie_tolerance;  // absent: the network among all moves
  std::optional<planning::TieBreak> route_tie_break;  // absent: the model's
  std::vector<std::filesystem::path> ensemble;
  std::optional<double> route_unseen_land_cost;  // absent: the model's
  std::optional<double> route_unseen_land_prior_cells;  // absent: the model's
  std::optional<double> route_unknown_cost;             // absent: the model's
  std::optional<bool> route_defer_repricing;            // absent: the model's
  std::optional<double> route_unseen_land_landmass_prior_cells;  // absent: the model's
};

// A route setting that overrides the model's: absent, the model's stands; given, it must
// lie in `range` (planning::RouteCosts' own rule, said as the key).
void add_route_override(config::ParamTable<PolicyParams>& t, const std::string& name,
                        std::optional<double> PolicyParams::*field, config::Range range,
                        std::string doc) {
  t.custom(
       name, "number", "the model's",
       [field, range](const config::ConfigNode& parent, const std::string& key, PolicyParams& p) {
         const double v = parent.required<double>(key);
         if (!range.contains(v))
           parent.fail(key, "must be " + range.text(false) + ", got " + config::format_number(v));
         p.*field = v;
       },
       [field](const PolicyParams& p) {
         return p.*field ? nlohmann::json(*(p.*field)) : nlohmann::json(nullptr);
       },
       std::move(doc))
      .written_if([field](const PolicyParams& p) { return (p.*field).has_value(); });
}

PolicyOptions options_of(const PolicyParams& p) {
  PolicyOptions o;
  o.shield = p.shield;
  o.route_unseen_land_cost = p.route_unseen_land_cost;
  o.route_unseen_land_prior_cells = p.route_unseen_land_prior_cells;
  o.route_unknown_cost = p.route_unknown_cost;
  o.route_defer_repricing = p.route_defer_repricing;
  o.route_unseen_land_landmass_prior_cells = p.route_unseen_land_landmass_prior_cells;
  o.revisit_limit = p.revisit_limit;
  o.route_margin = p.route_margin;
  o.route_tie_tolerance = p.route_tie_tolerance;
  o.route_tie_break = p.route_tie_break;
  for (const auto& e : p.ensemble) o.ensemble.push_back(e.string());
  return o;
}

config::ParamTable<PolicyParams> policy_params() {
  config::ParamTable<PolicyParams> t;
  t.add("model", &PolicyParams::model, "model file (.safetensors), relative to the planner config")
      .required()
      .add("deterministic", &PolicyParams::deterministic,
           "argmax of the outputs; false: sample from their softmax")
      .add("seed", &PolicyParams::seed, "sampling stream (deterministic: false), reset per episode")
      .add("shield", &PolicyParams::shield,
           "never move into what the radar shows as an obstacle (the likeliest safe move instead)")
      .add("revisit_limit", &PolicyParams::revisit_limit,
           "guided models: at a cell visited more than this many times this episode, take the "
           "route's next move (0: never); breaks the cycles a deterministic policy can fall into",
           config::Range::non_negative())
      .add("route_margin", &PolicyParams::route_margin,
           "guided models, deterministic: take the route's next move unless the network's "
           "most probable move beats it by more than this many nats of logit (0: the network "
           "decides; docs/generalisation.md, \"What the network adds\")",
           config::Range::non_negative())
      .custom(
          "ensemble", "list of paths", "none",
          [](const config::ConfigNode& parent, const std::string& key, PolicyParams& p) {
            for (const auto& e : parent.elements(key))
              p.ensemble.push_back(parent.resolve_path(e.as<std::string>()));
          },
          [](const PolicyParams& p) {
            nlohmann::json j = nlohmann::json::array();
            for (const auto& e : p.ensemble) j.push_back(e.string());
            return j;
          },
          "more model files of the same observation (relative to the planner config), their "
          "outputs averaged with the model's")
      .written_if([](const PolicyParams& p) { return !p.ensemble.empty(); });
  add_route_override(t, "route_unseen_land_cost", &PolicyParams::route_unseen_land_cost,
                     planning::RouteCosts::unseen_land_range(),
                     "guided models: the route may cross charted land no scan has shown at this "
                     "cost per cell (0: round it), as dstar_lite's unseen_land_cost");
  add_route_override(t, "route_unseen_land_prior_cells",
                     &PolicyParams::route_unseen_land_prior_cells,
                     planning::RouteCosts::prior_cells_range(),
                     "guided models: 0 keeps the route's cost of unseen charted land fixed; N "
                     "learns it from the scans, the cost the prior weighing as N cells, as "
                     "dstar_lite's unseen_land_prior_cells");
  add_route_override(t, "route_unknown_cost", &PolicyParams::route_unknown_cost,
                     planning::RouteCosts::unknown_range(),
                     "guided models: the route's cost per cell of a cell neither the chart nor a "
                     "scan has shown (1: free), as dstar_lite's unknown_cost");
  t.custom(
       "route_defer_repricing", "bool", "the model's",
       [](const config::ConfigNode& parent, const std::string& key, PolicyParams& p) {
         p.route_defer_repricing = parent.required<bool>(key);
       },
       [](const PolicyParams& p) {
         return p.route_defer_repricing ? nlohmann::json(*p.route_defer_repricing)
                                        : nlohmann::json(nullptr);
       },
       "guided models with route_unseen_land_prior_cells: the route is repriced by what a "
       "scan shows of the chart's land after the move is decided, as dstar_lite's "
       "defer_repricing")
      .written_if([](const PolicyParams& p) { return p.route_defer_repricing.has_value(); });
  add_route_override(t, "route_unseen_land_landmass_prior_cells",
                     &PolicyParams::route_unseen_land_landmass_prior_cells,
                     planning::RouteCosts::landmass_prior_cells_range(),
                     "guided models with route_unseen_land_prior_cells: 0, the learned cost holds "
                     "chart-wide; M, each landmass learns its own, as dstar_lite's "
                     "unseen_land_landmass_prior_cells");
  t.custom(
       "route_tie_tolerance", "number", "off",
       [](const config::ConfigNode& parent, const std::string& key, PolicyParams& p) {
         const double v = parent.required<double>(key);
         if (!(v >= 0.0 && v <= 1e6))
           parent.fail(key, "must be from 0 to 1e6 cells, got " + config::format_number(v));
         p.route_tie_tolerance = v;
       },
       [](const PolicyParams& p) {
         return p.route_tie_tolerance ? nlohmann::json(*p.route_tie_tolerance)
                                      : nlohmann::json(nullptr);
       },
       "guided models, deterministic: the network's most probable move among those whose cost "
       "to the goal by the route's search is within this many cells of the cheapest (0: among "
       "the route's equally short moves; off: among all moves; docs/generalisation.md, "
       "\"Choosing among the route's equals\")")
      .written_if([](const PolicyParams& p) { return p.route_tie_tolerance.has_value(); });
  t.add_choice("route_tie_break", &PolicyParams::route_tie_break,
               {{"model", std::nullopt},
                {"action_order", planning::TieBreak::kActionOrder},
                {"goal_bearing", planning::TieBreak::kGoalBearing}},
               "guided models: how the route chooses among equally short moves, as dstar_lite's "
               "tie_break (model: as the model was trained, action_order unless its training "
               "config set observation.route_tie_break)")
      .written_if([](const PolicyParams& p) { return p.route_tie_break.has_value(); });
  return t;
}
}  // namespace

void register_policy_planner() {
  static bool registered = false;
  if (registered) return;
  registered = true;
  planning::add_planner_registration([](planning::PlannerRegistry& registry) {
    registry.add("policy",
                 "a trained network (PPO, ...) from a model file: argmax or sampled moves",
                 policy_params(), [](const PolicyParams& p) -> std::unique_ptr<planning::Planner> {
                   return std::make_unique<PolicyPlanner>(p.model.string(), p.deterministic, p.seed,
                                                          options_of(p));
                 });
  });
}

}  // namespace usv::rl
