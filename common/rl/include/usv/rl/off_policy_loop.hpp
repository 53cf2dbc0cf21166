#pragma once
// The environment loop DQN and discrete SAC share, so that the two differ only in how
// they act and learn. Per vec step: act on every env, step them, store each transition
// (reward x reward_scale) in the replay buffer and report finished episodes. Once more
// than learning_starts env steps have been taken, a gradient step every
// train_frequency vec steps, and the targets updated when target_update_interval env
// steps have passed since the last update. A metrics row every log_interval env steps
// and after the last step.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "usv/nn/tensor.hpp"
#include "usv/rl/learner.hpp"
#include "usv/rl/replay.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {

struct OffPolicySchedule {
  long long vec_steps = 0;  // loop iterations; each steps every env once
  int train_frequency = 1;
  long long learning_starts = 0;
  long long target_update_interval = 1;
  long long log_interval = 1;
  double reward_scale = 1.0;
};

// The schedule from a DqnConfig or SacConfig (same key names), for a run of `steps`
// env steps over `n_envs` envs.
template <class OffPolicyConfig>
OffPolicySchedule schedule_of(const OffPolicyConfig& c, long long steps, int n_envs) {
  OffPolicySchedule s;
  s.vec_steps = steps / n_envs;
  s.train_frequency = c.train_frequency;
  s.learning_starts = c.learning_starts;
  s.target_update_interval = c.target_update_interval;
  s.log_interval = c.log_interval;
  s.reward_scale = c.reward_scale;
  return s;
}

// What an off-policy algorithm adds to the loop.
class OffPolicyAlgorithm {
 public:
  virtual ~OffPolicyAlgorithm() = default;
  // One action per env for `observations` (one column per env); `global_step` is the
  // env steps taken so far.
  virtual void act(const nn::Matrix& observations, long long global_step,
                   std::vector<int>& actions) = 0;
  virtual void gradient_step() = 0;
  virtual void update_targets() = 0;
  // The algorithm's metrics.csv values since the previous row (it then starts new sums).
  virtual std::vector<std::pair<std::string, double>> take_metrics() = 0;
};

void run_off_policy(VecEnv& envs, ReplayBuffer& replay, const OffPolicySchedule& schedule,
                    OffPolicyAlgorithm& algorithm,
                    const std::function<void(const MetricsRow&)>& on_update,
                    const std::function<void(const EpisodeStats&)>& on_episode);

}  // namespace usv::rl
