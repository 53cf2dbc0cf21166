#pragma once
// A training run, read from one YAML file and validated in one place:
//
//   algorithm: ppo
//   scenario: ../scenarios/x.yaml
//   observation: {mode: egocentric, sensing: true}
//   ppo: {n_envs: 10, n_steps: 150}
//
// Every key is declared once, in train_config_params() (name, field, default, range,
// doc); reading, checking, to_json and `usv train --list-keys` come from that table.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "usv/nn/activations.hpp"
#include "usv/archipelago/archipelago.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/knowledge/knowledge_config.hpp"
#include "usv/config/config_node.hpp"
#include "usv/config/param_table.hpp"
#include "usv/rl/observation.hpp"
#include "usv/rl/reward_shaping.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::rl {

struct PpoConfig {
  int n_envs = 10;                   // parallel envs; batch = n_envs * n_steps
  int n_steps = 150;                 // steps per env per rollout (10 x 150 = 1500, Table 2)
  int epochs = 10;                   // passes over each batch
  int minibatches = 4;               // minibatches per epoch
  double gamma = 0.99;               // discount (Table 2)
  double gae_lambda = 0.95;          // GAE lambda
  double clip = 0.2;                 // PPO clip range (Table 2)
  double entropy_coef = 0.01;        // entropy bonus weight
  double value_coef = 0.5;           // critic loss weight (CleanRL's vf_coef)
  double max_grad_norm = 0.5;        // global norm clip, per network
  double actor_lr = 1e-4;            // Table 2
  double critic_lr = 3e-4;           // Table 2
  bool anneal_lr = false;            // linear decay to 0 over the run
  bool normalize_advantages = true;  // per minibatch, as CleanRL
  // The learner sees reward x reward_scale (logs and returns stay unscaled). The paper's
  // rewards reach +-300 per episode; at Table 2's critic lr the value head would take
  // most of a run just to reach that scale (explained variance < 0.1 for 1e5 steps).
  double reward_scale = 1.0;
  // Weight of a cross-entropy term towards the oracle's move (the first move of a shortest
  // route on the TRUE chart, which the trainer knows and the learner never sees), on the
  // states the learner's own rollouts reach: on-policy imitation of a privileged teacher
  // (DAgger's aggregation, the learner's own states), beside the PPO surrogate. 0: off.
  double imitation_coef = 0.0;
  // Guided belief models: moves are sampled, and learnt, only among those the route's search
  // finds equally short (the policy planner's route_tie_tolerance: 0), so the policy learns
  // which of the route's equals to take. false: among all moves.
  bool route_ties = false;
  int batch() const { return n_envs * n_steps; }
  int minibatch_size() const { return batch() / minibatches; }
};

struct DqnConfig {
  int n_envs = 4;                          // parallel envs; one vec step = n_envs env steps
  int buffer_size = 50000;                 // replay capacity (transitions)
  long long learning_starts = 5000;        // env steps of pure exploration before learning
  int batch_size = 128;                    // transitions per gradient step
  int train_frequency = 2;                 // a gradient step every this many vec steps
  long long target_update_interval = 500;  // env steps between target updates
  double tau = 1.0;                        // target update: 1 = copy, < 1 = Polyak
  double learning_rate = 2.5e-4;           // Adam
  double gamma = 0.99;
  double epsilon_start = 1.0;
  double epsilon_end = 0.05;
  double exploration_fraction = 0.5;  // of total_steps, for the linear epsilon decay
  bool double_dqn = true;
  double huber_delta = 1.0;
  double max_grad_norm = 10.0;
  long long log_interval = 1500;  // env steps per metrics.csv row
  double reward_scale = 1.0;      // as PpoConfig::reward_scale
};

struct SacConfig {
  int n_envs = 4;
  int buffer_size = 50000;
  long long learning_starts = 5000;  // env steps of uniform random actions first
  int batch_size = 128;
  int train_frequency = 2;  // a gradient step (critic, actor, alpha) every this many vec steps
  long long target_update_interval = 1;  // env steps between target updates
  double tau = 0.005;                    // Polyak factor of the target critics (1: copy)
  double actor_lr = 3e-4;
  double critic_lr = 3e-4;
  double alpha_lr = 3e-4;
  double gamma = 0.99;
  double alpha = 0.2;  // initial (autotune) or fixed temperature
  bool autotune = true;
  // Target entropy = scale * log(8). CleanRL sac_atari uses 0.89, which keeps the policy
  // near uniform (1.85 of at most 2.08 nats) here: its sampled episodes rarely reach a goal.
  double target_entropy_scale = 0.3;
  double max_grad_norm = 10.0;
  long long log_interval = 1500;
  double reward_scale = 1.0;
};

struct NetworkConfig {
  std::vector<int> conv_channels{8, 8};  // 3x3 convs on the radar image (no-op without sensing)
  std::vector<int> hidden{64, 64};
  nn::Activation activation = nn::Activation::tanh;
  int conv_stride = 1;  // every conv layer (3x3, padding 1); 2 halves the image per layer
};

struct ConvergenceConfig {
  int window = 50;    // episodes in the moving average of return
  double band = 0.1;  // half-width, as a fraction of the moving average's range
};

struct GeneratedCharts {
  int count = 0;
  std::uint64_t seed = 1;
  archipelago::ArchipelagoConfig chart;
};

// More env steps than a run can take (1e12: years at this trainer's speed). Beyond ~9e18 the
// round-up to whole batches overflowed and a run of "9223372036854775807 steps" trained none.
constexpr long long kMaxTotalSteps = 1'000'000'000'000;

struct TrainConfig {
  std::string file;  // where it was read from
  std::string algorithm = "ppo";
  std::filesystem::path scenario_path;
  scenario::Scenario scenario;
  std::uint64_t seed = 1;
  long long total_steps = 300000;  // 1..kMaxTotalSteps
  int threads = 2;
  ObservationMode observation_mode = ObservationMode::kPaper;
  bool sensing = true;
  MemoryConfig memory;             // observation mode belief
  // Guided: how the route the network is shown breaks its ties (observation.route_tie_break;
  // recorded in the model, ObservationSpec::route_tie_break).
  planning::TieBreak route_tie_break = planning::TieBreak::kActionOrder;
  RewardShaping shaping;           // shaping.*
  // Start from this model's networks instead of fresh ones (fine-tuning, the paper's
  // continued training on a new scene); empty: fresh networks.
  std::filesystem::path init_from;
  std::vector<knowledge::KnowledgeConfig> knowledge;  // empty: {scenario.knowledge}
  GeneratedCharts generated;
  NetworkConfig network;
  PpoConfig ppo;
  DqnConfig dqn;
  SacConfig sac;
  ConvergenceConfig convergence;
};

// Known algorithms (the `algorithm:` values).
std::vector<std::string> known_algorithms();

// Every key of a training config; list() gives the rows of `usv train --list-keys`.
const config::ParamTable<TrainConfig>& train_config_params();

// Throws config::ConfigError naming file, key and value for anything wrong.
TrainConfig load_train_config(const std::filesystem::path& path);
TrainConfig read_train_config(const config::ConfigNode& node);

// The observation spec stored in a model file; throws nn::ModelFileError naming it.
ObservationSpec model_observation_spec(const std::filesystem::path& model);
// What the learner of `config` sees on `grid` (the first training chart): the config's observation, or with init_from
// the model's (its chart size and distance scale kept; any other difference throws
// nn::ModelFileError naming the model).
ObservationSpec observation_spec_for(const TrainConfig& config, const core::Grid& grid);

// Everything that shaped the run, for the model file and summary.json: of the learner
// sections only that of config.algorithm (model files written before this recorded all
// three; readers ignore the others).
nlohmann::json to_json(const TrainConfig& config);

}  // namespace usv::rl
