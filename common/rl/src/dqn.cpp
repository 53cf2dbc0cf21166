#include "usv/rl/dqn.hpp"

#include <chrono>
#include <cmath>

#include "nn/adam.hpp"
#include "nn/clip.hpp"
#include "nn/losses.hpp"
#include "nn/network.hpp"
#include "usv/core/rng.hpp"
#include "usv/rl/ppo.hpp"
#include "usv/rl/replay.hpp"

namespace usv::rl {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

enum Stream : std::uint64_t {
  kEnvStream = 1,
  kInitStream = 2,
  kExploreStream = 3,
  kReplayStream = 4
};

int argmax_column(const nn::Matrix& m, Eigen::Index col) {
  Eigen::Index best = 0;
  for (Eigen::Index a = 1; a < m.rows(); ++a) {
    if (m(a, col) > m(best, col)) best = a;
  }
  return static_cast<int>(best);
}

class DqnLearner : public Learner {
 public:
  DqnLearner(const TrainConfig& config, const TrainingCharts& charts)
      : config_(config),
        c_(config.dqn),
        spec_(make_observation_spec(config.observation_mode, config.sensing, *charts.front().grid,
                                    config.scenario.episode)),
        explore_(core::mix_seed(config.seed, kExploreStream)),
        replay_rng_(core::mix_seed(config.seed, kReplayStream)) {
    envs_ = std::make_unique<VecEnv>(charts, config_.scenario.episode, config_.scenario.start_goal,
                                     spec_, c_.n_envs, core::mix_seed(config_.seed, kEnvStream));
    nn::Rng init_rng(core::mix_seed(config_.seed, kInitStream));
    const auto arch = critic_architecture(config_.network, spec_);
    auto q_arch = arch;
    q_arch.output_dim = core::kActionCount;
    q_ = std::make_unique<nn::Network>(q_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 1.0});
    target_ = std::make_unique<nn::Network>(q_arch);
    target_->copy_from(*q_);
    opt_ = std::make_unique<nn::Adam>(q_->parameters(),
                                      nn::AdamOptions{c_.learning_rate, 0.9, 0.999, 1e-8});
    replay_ = std::make_unique<ReplayBuffer>(spec_.input_dim(), c_.buffer_size);
    steps_ = (config_.total_steps + c_.n_envs - 1) / c_.n_envs * c_.n_envs;
  }

  void train(const std::function<void(const MetricsRow&)>& on_update,
             const std::function<void(const EpisodeStats&)>& on_episode) override {
    const int n = envs_->size();
    const long long vec_steps = steps_ / n;
    const double decay_steps = std::max(1.0, c_.exploration_fraction * static_cast<double>(steps_));
    nn::Matrix before;
    std::vector<int> actions(static_cast<std::size_t>(n));
    long long last_target = 0, last_log = 0;
    int row_index = 0;
    double loss_sum = 0.0, q_sum = 0.0, act_seconds = 0.0, learn_seconds = 0.0;
    long long grad_steps = 0;
    auto row_start = Clock::now();
    for (long long t = 0; t < vec_steps; ++t) {
      const auto t_act = Clock::now();
      const long long global = envs_->total_steps();
      const double epsilon =
          c_.epsilon_start + (c_.epsilon_end - c_.epsilon_start) *
                                 std::min(1.0, static_cast<double>(global) / decay_steps);
      before = envs_->observations();
      const nn::Matrix& q = q_->forward(before);
      for (int e = 0; e < n; ++e) {
        actions[static_cast<std::size_t>(e)] =
            explore_.uniform01() < epsilon
                ? static_cast<int>(explore_.uniform_int(core::kActionCount))
                : argmax_column(q, e);
      }
      envs_->step(actions);
      for (int e = 0; e < n; ++e) {
        replay_->add(before.col(e), envs_->observations().col(e), actions[static_cast<std::size_t>(e)],
                     static_cast<float>(envs_->rewards()[static_cast<std::size_t>(e)] * c_.reward_scale),
                     envs_->dones()[static_cast<std::size_t>(e)]);
      }
      if (on_episode) {
        for (const auto& s : envs_->finished()) on_episode(s);
      }
      envs_->finished().clear();
      act_seconds += seconds_since(t_act);

      const long long now = envs_->total_steps();
      if (now > c_.learning_starts && t % c_.train_frequency == 0) {
        const auto t_learn = Clock::now();
        const auto [loss, q_mean] = gradient_step();
        loss_sum += loss;
        q_sum += q_mean;
        ++grad_steps;
        if (now - last_target >= c_.target_update_interval) {
          if (c_.tau >= 1.0) {
            target_->copy_from(*q_);
          } else {
            target_->polyak_update(*q_, c_.tau);
          }
          last_target = now;
        }
        learn_seconds += seconds_since(t_learn);
      }
      if (now - last_log >= c_.log_interval || t + 1 == vec_steps) {
        if (on_update) {
          MetricsRow row;
          row.update = row_index;
          row.global_step = now;
          row.values = {{"learning_rate", c_.learning_rate},
                        {"epsilon", epsilon},
                        {"td_loss", grad_steps ? loss_sum / grad_steps : 0.0},
                        {"q_mean", grad_steps ? q_sum / grad_steps : 0.0},
                        {"gradient_steps", static_cast<double>(grad_steps)},
                        {"buffer_size", static_cast<double>(replay_->size())}};
          row.rollout_seconds = act_seconds;
          row.update_seconds = learn_seconds;
          row.steps_per_second = (now - last_log) / std::max(1e-9, seconds_since(row_start));
          on_update(row);
        }
        ++row_index;
        last_log = now;
        loss_sum = q_sum = act_seconds = learn_seconds = 0.0;
        grad_steps = 0;
        row_start = Clock::now();
      }
    }
  }

  std::vector<nn::NamedNetwork> networks() const override {
    return {{"q", q_.get()}, {"q_target", target_.get()}};
  }
  std::string policy_network() const override { return "q"; }
  const ObservationSpec& spec() const override { return spec_; }
  long long planned_steps() const override { return steps_; }

 private:
  // One Huber TD step on a uniform minibatch; returns (loss, mean Q of the taken actions).
  std::pair<double, double> gradient_step() {
    const int b = c_.batch_size;
    replay_->sample(b, replay_rng_);
    const auto& r = *replay_;
    const nn::Matrix q_next_target = target_->forward(r.batch_next);
    std::vector<int> next_action(static_cast<std::size_t>(b));
    if (c_.double_dqn) {
      const nn::Matrix& q_next_online = q_->forward(r.batch_next);
      for (int j = 0; j < b; ++j)
        next_action[static_cast<std::size_t>(j)] = argmax_column(q_next_online, j);
    } else {
      for (int j = 0; j < b; ++j)
        next_action[static_cast<std::size_t>(j)] = argmax_column(q_next_target, j);
    }
    target_y_.resize(1, b);
    for (int j = 0; j < b; ++j) {
      const auto k = static_cast<std::size_t>(j);
      target_y_(0, j) = static_cast<float>(r.batch_rewards[k] + c_.gamma * (1.0 - r.batch_dones[k]) *
                                                                     q_next_target(next_action[k], j));
    }
    // The online forward for the loss comes last: backward uses its cached activations.
    const nn::Matrix& q_all = q_->forward(r.batch_obs);
    taken_.resize(1, b);
    for (int j = 0; j < b; ++j)
      taken_(0, j) = q_all(r.batch_actions[static_cast<std::size_t>(j)], j);
    nn::Matrix grad_taken;
    const double loss =
        nn::huber_loss<float>(taken_, target_y_, static_cast<float>(c_.huber_delta), &grad_taken);
    grad_q_ = nn::Matrix::Zero(core::kActionCount, b);
    for (int j = 0; j < b; ++j)
      grad_q_(r.batch_actions[static_cast<std::size_t>(j)], j) = grad_taken(0, j);
    q_->zero_grad();
    q_->backward(grad_q_);
    nn::clip_grad_norm(q_->parameters(), c_.max_grad_norm);
    opt_->step();
    return {loss, static_cast<double>(taken_.mean())};
  }

  TrainConfig config_;
  DqnConfig c_;
  ObservationSpec spec_;
  std::unique_ptr<VecEnv> envs_;
  std::unique_ptr<nn::Network> q_, target_;
  std::unique_ptr<nn::Adam> opt_;
  core::Rng explore_;
  core::Rng replay_rng_;
  long long steps_ = 0;
  std::unique_ptr<ReplayBuffer> replay_;
  // Minibatch scratch.
  nn::Matrix target_y_, taken_, grad_q_;
};

}  // namespace

std::unique_ptr<Learner> make_dqn_learner(const TrainConfig& config,
                                          const TrainingCharts& charts) {
  return std::make_unique<DqnLearner>(config, charts);
}

}  // namespace usv::rl
