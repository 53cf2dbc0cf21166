#include "usv/rl/dqn.hpp"

#include <algorithm>
#include <cmath>

#include "usv/nn/adam.hpp"
#include "usv/nn/clip.hpp"
#include "usv/nn/losses.hpp"
#include "usv/nn/network.hpp"
#include "usv/core/rng.hpp"
#include "usv/rl/ppo.hpp"
#include "usv/rl/off_policy_loop.hpp"
#include "usv/rl/replay.hpp"

namespace usv::rl {

namespace {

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

class DqnLearner : public Learner, private OffPolicyAlgorithm {
 public:
  DqnLearner(const TrainConfig& config, const TrainingCharts& charts)
      : config_(config),
        c_(config.dqn),
        spec_(observation_spec_for(config, *charts.front().grid)),
        explore_(core::mix_seed(config.seed, kExploreStream)),
        replay_rng_(core::mix_seed(config.seed, kReplayStream)) {
    envs_ = std::make_unique<VecEnv>(charts, config_.scenario.episode, config_.scenario.start_goal,
                                     spec_, c_.n_envs, core::mix_seed(config_.seed, kEnvStream));
    envs_->set_shaping(config_.shaping);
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
    run_off_policy(*envs_, *replay_, schedule_of(c_, steps_, envs_->size()), *this, on_update,
                   on_episode);
  }

  std::vector<nn::NamedNetwork> networks() const override {
    return {{"q", q_.get()}, {"q_target", target_.get()}};
  }
  std::string policy_network() const override { return "q"; }
  const ObservationSpec& spec() const override { return spec_; }
  long long planned_steps() const override { return steps_; }

 private:
  // Epsilon-greedy on the online network; epsilon decays linearly over
  // exploration_fraction of the run.
  void act(const nn::Matrix& observations, long long global_step,
           std::vector<int>& actions) override {
    const double decay_steps =
        std::max(1.0, c_.exploration_fraction * static_cast<double>(steps_));
    epsilon_ = c_.epsilon_start + (c_.epsilon_end - c_.epsilon_start) *
                                      std::min(1.0, static_cast<double>(global_step) / decay_steps);
    const nn::Matrix& q = q_->forward(observations);
    for (int e = 0; e < static_cast<int>(actions.size()); ++e) {
      actions[static_cast<std::size_t>(e)] =
          explore_.uniform01() < epsilon_ ? static_cast<int>(explore_.uniform_int(core::kActionCount))
                                          : argmax_column(q, e);
    }
  }

  void gradient_step() override {
    const auto [loss, q_mean] = td_step();
    loss_sum_ += loss;
    q_sum_ += q_mean;
    ++grad_steps_;
  }

  void update_targets() override {
    if (c_.tau >= 1.0) {
      target_->copy_from(*q_);
    } else {
      target_->polyak_update(*q_, c_.tau);
    }
  }

  std::vector<std::pair<std::string, double>> take_metrics() override {
    const double g = static_cast<double>(grad_steps_);
    std::vector<std::pair<std::string, double>> values = {
        {"learning_rate", c_.learning_rate},
        {"epsilon", epsilon_},
        {"td_loss", grad_steps_ ? loss_sum_ / g : 0.0},
        {"q_mean", grad_steps_ ? q_sum_ / g : 0.0},
        {"gradient_steps", g},
        {"buffer_size", static_cast<double>(replay_->size())}};
    loss_sum_ = q_sum_ = 0.0;
    grad_steps_ = 0;
    return values;
  }

  // One Huber TD step on a uniform minibatch; returns (loss, mean Q of the taken actions).
  std::pair<double, double> td_step() {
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
  // Since the last metrics row.
  double epsilon_ = 1.0, loss_sum_ = 0.0, q_sum_ = 0.0;
  long long grad_steps_ = 0;
};

}  // namespace

std::unique_ptr<Learner> make_dqn_learner(const TrainConfig& config,
                                          const TrainingCharts& charts) {
  return std::make_unique<DqnLearner>(config, charts);
}

}  // namespace usv::rl
