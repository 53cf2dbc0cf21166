#pragma once
// A uniform replay ring buffer for the off-policy learners (DQN, SAC): one column per
// transition for observations, sampled with the run's own generator.
#include <algorithm>
#include <vector>

#include "usv/nn/tensor.hpp"
#include "usv/core/rng.hpp"

namespace usv::rl {

class ReplayBuffer {
 public:
  ReplayBuffer(int input_dim, int capacity)
      : obs_(input_dim, capacity),
        next_obs_(input_dim, capacity),
        actions_(static_cast<std::size_t>(capacity)),
        rewards_(static_cast<std::size_t>(capacity)),
        dones_(static_cast<std::size_t>(capacity)) {}

  void add(const Eigen::Ref<const nn::Matrix>& obs, const Eigen::Ref<const nn::Matrix>& next_obs,
           int action, float reward, float done) {
    const auto c = static_cast<Eigen::Index>(cursor_);
    obs_.col(c) = obs;
    next_obs_.col(c) = next_obs;
    actions_[cursor_] = action;
    rewards_[cursor_] = reward;
    dones_[cursor_] = done;
    cursor_ = (cursor_ + 1) % actions_.size();
    size_ = std::min(size_ + 1, actions_.size());
  }

  // Fills the batch_* members with `n` transitions drawn uniformly with replacement.
  void sample(int n, core::Rng& rng) {
    batch_obs.resize(obs_.rows(), n);
    batch_next.resize(obs_.rows(), n);
    batch_actions.resize(static_cast<std::size_t>(n));
    batch_rewards.resize(static_cast<std::size_t>(n));
    batch_dones.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(rng.uniform_int(size_));
      batch_obs.col(j) = obs_.col(static_cast<Eigen::Index>(i));
      batch_next.col(j) = next_obs_.col(static_cast<Eigen::Index>(i));
      batch_actions[static_cast<std::size_t>(j)] = actions_[i];
      batch_rewards[static_cast<std::size_t>(j)] = rewards_[i];
      batch_dones[static_cast<std::size_t>(j)] = dones_[i];
    }
  }

  std::size_t size() const { return size_; }

  nn::Matrix batch_obs, batch_next;
  std::vector<int> batch_actions;
  std::vector<float> batch_rewards, batch_dones;

 private:
  nn::Matrix obs_, next_obs_;
  std::vector<int> actions_;
  std::vector<float> rewards_, dones_;
  std::size_t cursor_ = 0, size_ = 0;
};

}  // namespace usv::rl
