#pragma once
// N copies of the one core::Episode, stepped together, for on-policy training. Each
// env has its own start/goal stream (EpisodeSource seeded with mix_seed(seed, env)),
// and resets itself when an episode ends, so observations are always of a running
// episode.
#include <cstdint>
#include <memory>
#include <vector>

#include "nn/tensor.hpp"
#include "usv/core/episode.hpp"
#include "usv/rl/observation.hpp"
#include "usv/scenario/episode_source.hpp"

namespace usv::rl {

// One finished episode, for logs and curves.
struct EpisodeStats {
  int env = 0;
  long long end_step = 0;  // global env steps taken when it ended (all envs together)
  double episode_return = 0.0;
  int length = 0;
  core::Outcome outcome = core::Outcome::kTimeout;
};

class VecEnv {
 public:
  // Throws core::EpisodeSetupError for fixed pairs off the chart, on land, or not
  // connected (checked once, before any episode).
  VecEnv(std::shared_ptr<const core::Grid> grid, const core::EpisodeConfig& episode,
         const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
         std::uint64_t seed);

  int size() const { return static_cast<int>(envs_.size()); }
  const ObservationSpec& spec() const { return spec_; }

  // Observations of the running episodes: input_dim x n_envs.
  const nn::Matrix& observations() const { return obs_; }

  // Applies actions[i] to env i. rewards()/dones() then describe that step; a done env
  // has been reset and its column of observations() is the new episode's first.
  // Episodes that ended are appended to finished() (cleared by the caller).
  void step(const std::vector<int>& actions);

  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<float>& dones() const { return dones_; }
  std::vector<EpisodeStats>& finished() { return finished_; }
  long long total_steps() const { return total_steps_; }
  const core::Episode& env(int i) const { return envs_[static_cast<std::size_t>(i)]; }

 private:
  void reset_env(int i);
  void encode(int i);

  ObservationSpec spec_;
  std::vector<core::Episode> envs_;
  std::vector<scenario::EpisodeSource> sources_;
  std::vector<int> episode_index_;
  nn::Matrix obs_;
  std::vector<float> rewards_;
  std::vector<float> dones_;
  std::vector<EpisodeStats> finished_;
  long long total_steps_ = 0;
};

}  // namespace usv::rl
