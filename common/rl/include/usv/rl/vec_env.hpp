#pragma once
// N copies of the one core::Episode, stepped together, for training. Each env has
// its own start/goal stream per chart (EpisodeSource seeded with mix_seed(seed, env)
// on the first chart, mix_seed(mix_seed(seed, env), chart) on the others), and resets
// itself when an episode ends, so observations are always of a running episode.
//
// With several charts, episode j of env i runs on chart (i + j) mod N: every chart
// gets the same share of episodes and every env sees every chart, with no randomness
// to seed. All charts must give the same observation (same radar image size; the
// paper's observation also needs the same chart size), which is checked up front.
#include <cstdint>
#include <memory>
#include <vector>

#include "usv/nn/tensor.hpp"
#include "usv/core/episode.hpp"
#include "usv/rl/observation.hpp"
#include "usv/rl/reward_shaping.hpp"
#include "usv/scenario/episode_source.hpp"

namespace usv::rl {

// One finished episode, for logs and curves.
struct EpisodeStats {
  int env = 0;
  long long end_step = 0;  // global env steps taken when it ended (all envs together)
  double episode_return = 0.0;
  int length = 0;
  core::Outcome outcome = core::Outcome::kTimeout;
  int chart = 0;  // index into the charts the VecEnv was built with
};

// A chart to train on, with the name errors use (its file). `grid` is the truth the
// episodes run on; `believed` what the learner's memory starts from (null: the truth,
// the "known" knowledge mode).
struct TrainingChart {
  std::string name;
  std::shared_ptr<const core::Grid> grid;
  std::shared_ptr<const core::Grid> believed = nullptr;
  const core::Grid& belief_start() const { return believed ? *believed : *grid; }
};
using TrainingCharts = std::vector<TrainingChart>;

class VecEnv {
 public:
  // Throws core::EpisodeSetupError for fixed pairs off a chart, on land, or not
  // connected, and ObservationSpecError for a chart that does not fit `spec` (both
  // checked once, before any episode, and naming the chart).
  VecEnv(const TrainingCharts& charts, const core::EpisodeConfig& episode,
         const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
         std::uint64_t seed);
  // One chart.
  VecEnv(std::shared_ptr<const core::Grid> grid, const core::EpisodeConfig& episode,
         const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
         std::uint64_t seed);

  int size() const { return static_cast<int>(chart_.size()); }
  const ObservationSpec& spec() const { return spec_; }

  // Observations of the running episodes: input_dim x n_envs.
  const nn::Matrix& observations() const { return obs_; }

  // Applies actions[i] to env i. rewards()/dones() then describe that step; a done env
  // has been reset and its column of observations() is the new episode's first.
  // Episodes that ended are appended to finished() (cleared by the caller).
  void step(const std::vector<int>& actions);

  // Reward shaping on top of the scenario's reward (RewardShaping). The learner sees
  // it; episode returns in the logs stay the scenario's.
  void set_shaping(const RewardShaping& shaping);

  // The oracle's moves in env i: bit a is set when action a is the first move of a
  // shortest route to the goal on the TRUE chart (on a grid several often are), for a
  // learner that imitates it (PpoConfig::imitation_coef). Call enable_oracle() first: it
  // keeps each episode's distance field, as geodesic shaping does.
  void enable_oracle();
  std::uint8_t oracle_moves(int i) const;
  // The moves of env i that its route's search finds equally short (guided observations; the
  // policy planner's route_tie_tolerance: 0), as bits, among those the planner would be
  // allowed; every bit when the route has no way to the goal (the planner's network then
  // chooses among all moves too).
  std::uint8_t route_tie_moves(int i) const;
  // The next move of env i's route channel (guided observations), -1 without one: what
  // the learner is shown, for comparing its agreement with the oracle's.
  int route_move(int i) const;

  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<float>& dones() const { return dones_; }
  std::vector<EpisodeStats>& finished() { return finished_; }
  long long total_steps() const { return total_steps_; }
  void set_total_steps(long long steps) { total_steps_ = steps; }  // a resumed run's count
  const core::Episode& env(int i) const { return current(i); }
  int chart_of(int i) const { return chart_[static_cast<std::size_t>(i)]; }
  int charts() const { return n_charts_; }

 private:
  void reset_env(int i);
  void encode(int i);
  core::Episode& current(int i) { return envs_[slot(i, chart_of(i))]; }
  const core::Episode& current(int i) const { return envs_[slot(i, chart_of(i))]; }
  std::size_t slot(int env, int chart) const {
    return static_cast<std::size_t>(env) * static_cast<std::size_t>(n_charts_) +
           static_cast<std::size_t>(chart);
  }

  void compute_distance_field(int i);
  bool keeps_distance_fields() const { return oracle_ || shaping_.geodesic_per_cell != 0.0; }
  bool oracle_ = false;

  ObservationSpec spec_;
  int n_charts_ = 1;
  std::vector<std::shared_ptr<const core::Grid>> believed_;  // per chart
  std::vector<ObservationEncoder> encoders_;                  // per env
  RewardShaping shaping_;
  std::vector<std::vector<double>> distance_fields_;  // per env, when geodesic shaping
  // Per env and chart (slot()): the episode, its start/goal stream and how many
  // episodes that stream has given.
  std::vector<core::Episode> envs_;
  std::vector<scenario::EpisodeSource> sources_;
  std::vector<int> source_index_;
  std::vector<int> episodes_started_;  // per env, over all charts
  std::vector<int> chart_;             // per env: the chart of its running episode
  nn::Matrix obs_;
  std::vector<float> rewards_;
  std::vector<float> dones_;
  std::vector<EpisodeStats> finished_;
  long long total_steps_ = 0;
};

}  // namespace usv::rl
