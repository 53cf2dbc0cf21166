#include "usv/rl/off_policy_loop.hpp"

#include <algorithm>
#include <chrono>

namespace usv::rl {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

void run_off_policy(VecEnv& envs, ReplayBuffer& replay, const OffPolicySchedule& schedule,
                    OffPolicyAlgorithm& algorithm,
                    const std::function<void(const MetricsRow&)>& on_update,
                    const std::function<void(const EpisodeStats&)>& on_episode) {
  const int n = envs.size();
  nn::Matrix before;
  std::vector<int> actions(static_cast<std::size_t>(n));
  long long last_target = 0, last_log = 0;
  int row_index = 0;
  double act_seconds = 0.0, learn_seconds = 0.0;
  auto row_start = Clock::now();
  for (long long t = 0; t < schedule.vec_steps; ++t) {
    const auto t_act = Clock::now();
    before = envs.observations();
    algorithm.act(before, envs.total_steps(), actions);
    envs.step(actions);
    for (int e = 0; e < n; ++e) {
      const auto k = static_cast<std::size_t>(e);
      replay.add(before.col(e), envs.observations().col(e), actions[k],
                 static_cast<float>(envs.rewards()[k] * schedule.reward_scale), envs.dones()[k]);
    }
    if (on_episode) {
      for (const auto& s : envs.finished()) on_episode(s);
    }
    envs.finished().clear();
    act_seconds += seconds_since(t_act);

    const long long now = envs.total_steps();
    if (now > schedule.learning_starts && t % schedule.train_frequency == 0) {
      const auto t_learn = Clock::now();
      algorithm.gradient_step();
      if (now - last_target >= schedule.target_update_interval) {
        algorithm.update_targets();
        last_target = now;
      }
      learn_seconds += seconds_since(t_learn);
    }
    if (now - last_log >= schedule.log_interval || t + 1 == schedule.vec_steps) {
      auto values = algorithm.take_metrics();
      if (on_update) {
        MetricsRow row;
        row.update = row_index;
        row.global_step = now;
        row.values = std::move(values);
        row.rollout_seconds = act_seconds;
        row.update_seconds = learn_seconds;
        row.steps_per_second = (now - last_log) / std::max(1e-9, seconds_since(row_start));
        on_update(row);
      }
      ++row_index;
      last_log = now;
      act_seconds = learn_seconds = 0.0;
      row_start = Clock::now();
    }
  }
}

}  // namespace usv::rl
