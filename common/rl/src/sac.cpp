#include "usv/rl/sac.hpp"

#include <cmath>

#include "usv/nn/adam.hpp"
#include "usv/nn/clip.hpp"
#include "usv/nn/distributions.hpp"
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

class SacLearner : public Learner, private OffPolicyAlgorithm {
 public:
  SacLearner(const TrainConfig& config, const TrainingCharts& charts)
      : config_(config),
        c_(config.sac),
        spec_(observation_spec_for(config, *charts.front().grid)),
        explore_(core::mix_seed(config.seed, kExploreStream)),
        replay_rng_(core::mix_seed(config.seed, kReplayStream)),
        sample_rng_(core::mix_seed(config.seed, kExploreStream + 16)),
        replay_(spec_.input_dim(), c_.buffer_size) {
    envs_ = std::make_unique<VecEnv>(charts, config_.scenario.episode, config_.scenario.start_goal,
                                     spec_, c_.n_envs, core::mix_seed(config_.seed, kEnvStream));
    envs_->set_shaping(config_.shaping);
    nn::Rng init_rng(core::mix_seed(config_.seed, kInitStream));
    const auto actor_arch = actor_architecture(config_.network, spec_);
    auto q_arch = critic_architecture(config_.network, spec_);
    q_arch.output_dim = core::kActionCount;
    actor_ =
        std::make_unique<nn::Network>(actor_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 0.01});
    for (int k = 0; k < 2; ++k) {
      q_[k] = std::make_unique<nn::Network>(q_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 1.0});
      q_target_[k] = std::make_unique<nn::Network>(q_arch);
      q_target_[k]->copy_from(*q_[k]);
    }
    actor_opt_ = std::make_unique<nn::Adam>(actor_->parameters(),
                                            nn::AdamOptions{c_.actor_lr, 0.9, 0.999, 1e-4});
    auto q_params = q_[0]->parameters();
    for (const auto& p : q_[1]->parameters()) q_params.push_back(p);
    critic_opt_ =
        std::make_unique<nn::Adam>(q_params, nn::AdamOptions{c_.critic_lr, 0.9, 0.999, 1e-4});
    log_alpha_ = nn::Tensor::Constant(1, 1, static_cast<float>(std::log(c_.alpha)));
    log_alpha_grad_ = nn::Tensor::Zero(1, 1);
    alpha_opt_ = std::make_unique<nn::Adam>(
        nn::ParameterList<float>{{"log_alpha", {1}, &log_alpha_, &log_alpha_grad_}},
        nn::AdamOptions{c_.alpha_lr, 0.9, 0.999, 1e-4});
    target_entropy_ = c_.target_entropy_scale * std::log(static_cast<double>(core::kActionCount));
    steps_ = (config_.total_steps + c_.n_envs - 1) / c_.n_envs * c_.n_envs;
  }

  void train(const std::function<void(const MetricsRow&)>& on_update,
             const std::function<void(const EpisodeStats&)>& on_episode) override {
    run_off_policy(*envs_, replay_, schedule_of(c_, steps_, envs_->size()), *this, on_update,
                   on_episode);
  }

  std::vector<nn::NamedNetwork> networks() const override {
    return {{"actor", actor_.get()}, {"q1", q_[0].get()}, {"q2", q_[1].get()}};
  }
  std::string policy_network() const override { return "actor"; }
  const ObservationSpec& spec() const override { return spec_; }
  long long planned_steps() const override { return steps_; }

 private:
  struct Losses {
    double q = 0, actor = 0, entropy = 0;
  };

  // Uniform random actions until learning starts, then samples of the actor.
  void act(const nn::Matrix& observations, long long global_step,
           std::vector<int>& actions) override {
    if (global_step < c_.learning_starts) {
      for (auto& a : actions) a = static_cast<int>(explore_.uniform_int(core::kActionCount));
    } else {
      dist_.set_logits(actor_->forward(observations));
      actions = dist_.sample(sample_rng_);
    }
  }

  void gradient_step() override {
    const Losses l = sac_step();
    sums_.q += l.q;
    sums_.actor += l.actor;
    sums_.entropy += l.entropy;
    ++grad_steps_;
  }

  void update_targets() override {
    for (int k = 0; k < 2; ++k) q_target_[k]->polyak_update(*q_[k], c_.tau);
  }

  std::vector<std::pair<std::string, double>> take_metrics() override {
    const double g = grad_steps_ ? static_cast<double>(grad_steps_) : 1.0;
    std::vector<std::pair<std::string, double>> values = {
        {"alpha", std::exp(static_cast<double>(log_alpha_(0, 0)))},
        {"q_loss", sums_.q / g},
        {"actor_loss", sums_.actor / g},
        {"entropy", sums_.entropy / g},
        {"gradient_steps", static_cast<double>(grad_steps_)},
        {"buffer_size", static_cast<double>(replay_.size())}};
    sums_ = {};
    grad_steps_ = 0;
    return values;
  }

  // Critic, actor and (autotune) temperature on one uniform minibatch.
  Losses sac_step() {
    const int b = c_.batch_size;
    replay_.sample(b, replay_rng_);
    const double alpha = std::exp(static_cast<double>(log_alpha_(0, 0)));
    Losses out;

    // Critic: soft targets with exact expectations over the next actions.
    nn::Categorical next_pi(actor_->forward(replay_.batch_next));
    const nn::Matrix q1_next = q_target_[0]->forward(replay_.batch_next);
    const nn::Matrix& q2_next = q_target_[1]->forward(replay_.batch_next);
    target_.resize(1, b);
    for (int j = 0; j < b; ++j) {
      double v = 0.0;
      for (int a = 0; a < core::kActionCount; ++a) {
        const double q = std::min(q1_next(a, j), q2_next(a, j));
        v += next_pi.probs()(a, j) * (q - alpha * next_pi.log_probs()(a, j));
      }
      const auto jj = static_cast<std::size_t>(j);
      target_(0, j) = static_cast<float>(replay_.batch_rewards[jj] +
                                         c_.gamma * (1.0 - replay_.batch_dones[jj]) * v);
    }
    for (int k = 0; k < 2; ++k) {
      q_[k]->zero_grad();
      const nn::Matrix& q = q_[k]->forward(replay_.batch_obs);
      grad_.setZero(core::kActionCount, b);
      for (int j = 0; j < b; ++j) {
        const int a = replay_.batch_actions[static_cast<std::size_t>(j)];
        const double d = q(a, j) - target_(0, j);
        out.q += d * d / b;
        grad_(a, j) = static_cast<float>(2.0 * d / b);  // d/dq of mean((q - y)^2)
      }
      q_[k]->backward(grad_);
    }
    nn::clip_grad_norm(critic_opt_->parameters(), c_.max_grad_norm);
    critic_opt_->step();

    // Actor: expectation over actions of alpha log pi - min Q (the critics just updated).
    const nn::Matrix q1 = q_[0]->forward(replay_.batch_obs);
    const nn::Matrix q2 = q_[1]->forward(replay_.batch_obs);
    actor_->zero_grad();
    nn::Categorical pi(actor_->forward(replay_.batch_obs));
    // d/dz_k sum_a p_a g_a (g_a = alpha log p_a - Q_a) = p_k (g_k - sum_a p_a g_a).
    grad_.resize(core::kActionCount, b);
    double entropy_sum = 0.0, alpha_grad = 0.0;
    for (int j = 0; j < b; ++j) {
      double mean_g = 0.0, entropy = 0.0;
      for (int a = 0; a < core::kActionCount; ++a) {
        const double g = alpha * pi.log_probs()(a, j) - std::min(q1(a, j), q2(a, j));
        mean_g += pi.probs()(a, j) * g;
        entropy -= pi.probs()(a, j) * pi.log_probs()(a, j);
      }
      out.actor += mean_g / b;
      entropy_sum += entropy;
      for (int a = 0; a < core::kActionCount; ++a) {
        const double g = alpha * pi.log_probs()(a, j) - std::min(q1(a, j), q2(a, j));
        grad_(a, j) = static_cast<float>(pi.probs()(a, j) * (g - mean_g) / b);
      }
      // d/dlog_alpha of -alpha sum_a p_a (log p_a + H_target) = alpha (H - H_target).
      alpha_grad += alpha * (entropy - target_entropy_) / b;
    }
    actor_->backward(grad_);
    nn::clip_grad_norm(actor_->parameters(), c_.max_grad_norm);
    actor_opt_->step();
    out.entropy = entropy_sum / b;
    if (c_.autotune) {
      log_alpha_grad_(0, 0) = static_cast<float>(alpha_grad);
      alpha_opt_->step();
    }
    return out;
  }

  TrainConfig config_;
  SacConfig c_;
  ObservationSpec spec_;
  core::Rng explore_, replay_rng_;
  nn::Rng sample_rng_;
  ReplayBuffer replay_;
  std::unique_ptr<VecEnv> envs_;
  std::unique_ptr<nn::Network> actor_;
  std::unique_ptr<nn::Network> q_[2], q_target_[2];
  std::unique_ptr<nn::Adam> actor_opt_, critic_opt_, alpha_opt_;
  nn::Tensor log_alpha_, log_alpha_grad_;
  double target_entropy_ = 0.0;
  long long steps_ = 0;
  nn::Matrix target_, grad_;
  nn::Categorical dist_;  // acting scratch
  // Since the last metrics row.
  Losses sums_;
  long long grad_steps_ = 0;
};

}  // namespace

std::unique_ptr<Learner> make_sac_learner(const TrainConfig& config,
                                          const TrainingCharts& charts) {
  return std::make_unique<SacLearner>(config, charts);
}

}  // namespace usv::rl
