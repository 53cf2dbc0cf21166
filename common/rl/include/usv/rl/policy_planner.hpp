#pragma once
// The `policy` planner: runs a trained actor from a model file, encoding each
// observation with the same encoder as training (observation.hpp).
//
//   plugin: policy
//   model: ../../models/cnn_ppo_zhoushan.safetensors   # relative to this file
//
// Its parameters (model, deterministic, seed, shield, revisit_limit, route_unseen_land_cost,
// route_unseen_land_prior_cells, ...) are declared once in policy_planner.cpp; `usv planners
// policy` lists them with defaults and docs.
//
// revisit_limit: K: at a cell the USV has been at more than K times this episode, the move
// is the route's next one, not the network's. A deterministic policy can fall into a cycle
// (most often two cells, back and forth, until the step limit) that the visit channel of
// its memory does not break; the route, D* Lite on the belief map, is complete, so a cell
// handed to it stays handed, and every cycle ends after at most K rounds per cell. It needs
// a model with a route (guided belief models).
//
// ensemble: [more models]: models of the same observation (the same spec, e.g. the other
// training seeds) whose outputs are averaged with the model's before the argmax or the
// sample: one memory and route, one forward per model.
// The network run is the one the metadata key "policy_network" names ("actor" for PPO,
// "q" for DQN), "actor" if absent.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usv/nn/distributions.hpp"
#include "usv/nn/network.hpp"
#include "usv/planning/planner.hpp"
#include "usv/rl/observation.hpp"

namespace usv::rl {

// How a PolicyPlanner runs its model, beyond the model file (the `policy` config's keys).
struct PolicyOptions {
  // Never a move into what the radar shows as land (the likeliest safe move instead).
  bool shield = false;
  // When given, replaces the model's own (ObservationSpec::route.unseen_land).
  std::optional<double> route_unseen_land_cost;
  // When given, replaces the model's count (0: the cost stays fixed; N: the route learns it
  // from the scans, planning::RouteCosts).
  std::optional<double> route_unseen_land_prior_cells;
  // When given, replaces the model's route.landmass_prior_cells (0: the learned cost holds
  // chart-wide; M: each landmass learns its own, planning::RouteCosts).
  std::optional<double> route_unseen_land_landmass_prior_cells;
  // When given, replaces the model's ObservationSpec::route.unknown.
  std::optional<double> route_unknown_cost;
  // When given, replaces the model's ObservationSpec::route.defer_repricing.
  std::optional<bool> route_defer_repricing;
  // Guided models: at a cell visited more than this many times, the route's next move (0: never).
  int revisit_limit = 0;
  // Guided models, deterministic: the route's next move unless the network's most probable
  // move beats it by more than this many nats of logit (0: the network decides).
  double route_margin = 0.0;
  // Guided models, deterministic: the network's most probable move among those whose cost to
  // the goal by the route's search is within this many cells of the cheapest (0: among the
  // route's equally short moves); absent: among all moves.
  std::optional<double> route_tie_tolerance;
  // Guided models: how the route (its channel, and the moves revisit_limit and route_margin
  // hand to it) chooses among equally short moves; absent: as the model was trained
  // (ObservationSpec::route_tie_break).
  std::optional<planning::TieBreak> route_tie_break;
  // More model files of the same observation, their outputs averaged with the model's.
  std::vector<std::string> ensemble;
};

class PolicyPlanner : public planning::Planner {
 public:
  // Throws nn::ModelFileError for a missing, truncated or corrupt file, or one without
  // an actor and an observation spec, for a route cost given to a model without a route
  // read from the chart, and for a revisit limit or route margin given to a model without
  // a route; std::invalid_argument for a negative limit or margin, or a margin on sampled
  // moves.
  PolicyPlanner(const std::string& model_path, bool deterministic, std::uint64_t seed,
                const PolicyOptions& options = {});

  std::string type() const override { return "policy"; }
  // Throws ObservationSpecError when the model cannot see these episodes.
  void set_environment(std::shared_ptr<const core::Grid> chart,
                       const core::EpisodeConfig& episode) override;
  planning::PlanStatus begin_episode(core::Cell start, core::Cell goal) override;
  core::Action next_action(const core::Observation& observation) override;
  void after_action() override {
    if (encoder_) encoder_->after_action();
  }

  const ObservationSpec& spec() const { return spec_; }
  const std::string& algorithm() const { return algorithm_; }
  // The memory of a belief-mode model and, guided, its D* Lite route (for pictures).
  const core::BeliefMap* belief_map() const override {
    return encoder_ ? encoder_->belief() : nullptr;
  }
  std::vector<core::Cell> current_route() const override;
  // Moves of this episode the revisit limit or the route margin gave to the route.
  int route_takeovers() const { return route_takeovers_; }

 private:
  // The policy network's outputs for input_ (the ensemble's mean when there is one).
  nn::Matrix outputs();
  // The route's next move from the USV's cell, when there is one it may take.
  std::optional<core::Action> route_move(const core::Observation& observation) const;
  // The route's next move when the revisit limit hands this cell to the route.
  std::optional<core::Action> route_move_if_revisited(const core::Observation& observation) const;
  // The move among `logits` (the most probable), or the route's when it is within route_margin.
  core::Action argmax_or_route(const nn::Matrix& logits, const core::Observation& observation);

  std::string path_;
  bool deterministic_;
  std::uint64_t seed_;
  bool shield_ = false;
  int revisit_limit_ = 0;
  double route_margin_ = 0.0;
  std::optional<double> route_tie_tolerance_;
  int route_takeovers_ = 0;
  std::uint64_t episode_count_ = 0;
  std::unique_ptr<nn::Network> actor_;
  std::vector<std::unique_ptr<nn::Network>> ensemble_;  // averaged with actor_
  ObservationSpec spec_;
  std::string algorithm_;
  bool environment_set_ = false;
  std::shared_ptr<const core::Grid> chart_;  // the believed chart the memory starts from
  core::MotionRules rules_;
  std::unique_ptr<ObservationEncoder> encoder_;
  nn::Matrix input_;
  nn::Categorical dist_;
  nn::Rng rng_;
};

// Adds `policy` to planning::builtin_registry(); call once at the start of a program,
// before the registry's first use (usv, the planner node).
void register_policy_planner();

}  // namespace usv::rl
