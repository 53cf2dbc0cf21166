#include "usv/rl/vec_env.hpp"

#include <stdexcept>

#include "usv/core/rng.hpp"

namespace usv::rl {

VecEnv::VecEnv(std::shared_ptr<const core::Grid> grid, const core::EpisodeConfig& episode,
               const scenario::StartGoalConfig& start_goal, const ObservationSpec& spec, int n_envs,
               std::uint64_t seed)
    : spec_(spec) {
  if (n_envs <= 0)
    throw std::invalid_argument("n_envs must be positive, got " + std::to_string(n_envs));
  if (start_goal.mode == scenario::StartGoalMode::kFixed && start_goal.pairs.empty()) {
    throw core::EpisodeSetupError("start_goal: mode fixed needs at least one pair");
  }
  check_compatible(spec_, *grid, episode);
  envs_.reserve(static_cast<std::size_t>(n_envs));
  sources_.reserve(static_cast<std::size_t>(n_envs));
  for (int i = 0; i < n_envs; ++i) {
    envs_.emplace_back(grid, episode);
    sources_.emplace_back(*grid, episode, start_goal,
                          core::mix_seed(seed, static_cast<std::uint64_t>(i)));
  }
  episode_index_.assign(static_cast<std::size_t>(n_envs), 0);
  obs_.resize(spec_.input_dim(), n_envs);
  rewards_.assign(static_cast<std::size_t>(n_envs), 0.0f);
  dones_.assign(static_cast<std::size_t>(n_envs), 0.0f);
  for (int i = 0; i < n_envs; ++i) reset_env(i);
}

void VecEnv::reset_env(int i) {
  const auto k = static_cast<std::size_t>(i);
  const core::StartGoal pair = sources_[k].episode(episode_index_[k]++);
  envs_[k].reset(pair.start, pair.goal);
  encode(i);
}

void VecEnv::encode(int i) {
  encode_observation(spec_, envs_[static_cast<std::size_t>(i)].observation(), obs_.col(i).data());
}

void VecEnv::step(const std::vector<int>& actions) {
  if (static_cast<int>(actions.size()) != size()) {
    throw std::invalid_argument("VecEnv::step: " + std::to_string(actions.size()) +
                                " actions for " + std::to_string(size()) + " envs");
  }
  for (int i = 0; i < size(); ++i) {
    auto& env = envs_[static_cast<std::size_t>(i)];
    const core::StepResult r =
        env.step(core::action_from_int(actions[static_cast<std::size_t>(i)]));
    ++total_steps_;
    rewards_[static_cast<std::size_t>(i)] = static_cast<float>(r.reward);
    dones_[static_cast<std::size_t>(i)] = r.done() ? 1.0f : 0.0f;
    if (r.done()) {
      finished_.push_back({i, total_steps_, env.episode_return(), env.steps(), r.outcome});
      reset_env(i);
    } else {
      encode(i);
    }
  }
}

}  // namespace usv::rl
