#include "usv/rl/ppo.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "nn/clip.hpp"
#include "nn/distributions.hpp"
#include "usv/core/rng.hpp"
#include "usv/rl/ppo_math.hpp"

namespace usv::rl {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nn::Architecture base_architecture(const NetworkConfig& net, const ObservationSpec& spec) {
  nn::Architecture a;
  if (spec.sensing) {
    a.image = nn::ImageShape{1, spec.image_side(), spec.image_side()};
    for (int c : net.conv_channels) a.conv_channels.push_back(c);
  }
  a.scalar_dim = spec.scalar_dim();
  for (int h : net.hidden) a.hidden.push_back(h);
  a.activation = net.activation;
  return a;
}

// Seeds of the run's independent random streams, all derived from the one seed.
enum Stream : std::uint64_t {
  kEnvStream = 1,
  kInitStream = 2,
  kSampleStream = 3,
  kShuffleStream = 4
};

}  // namespace

nn::Architecture actor_architecture(const NetworkConfig& net, const ObservationSpec& spec) {
  auto a = base_architecture(net, spec);
  a.output_dim = core::kActionCount;
  return a;
}

nn::Architecture critic_architecture(const NetworkConfig& net, const ObservationSpec& spec) {
  auto a = base_architecture(net, spec);
  a.output_dim = 1;
  return a;
}

// What one thread holds for its share of a minibatch.
struct PpoTrainer::Half {
  nn::Matrix obs;
  std::vector<int> actions;
  nn::Vector old_logp;
  std::vector<float> advantages;
  nn::Matrix returns;
  nn::Categorical dist;
  nn::Matrix grad_logits, grad_value;
  // Sums over the half's samples.
  double policy_loss = 0, value_loss_sum = 0, entropy_sum = 0, kl_sum = 0;
  int clipped = 0;
};

PpoTrainer::PpoTrainer(const TrainConfig& config, const TrainingCharts& charts)
    : config_(config),
      spec_(make_observation_spec(config.observation_mode, config.sensing, *charts.front().grid,
                                  config.scenario.episode)),
      sample_rng_(core::mix_seed(config.seed, kSampleStream)),
      shuffle_seed_(core::mix_seed(config.seed, kShuffleStream)) {
  const auto& p = config_.ppo;
  envs_ = std::make_unique<VecEnv>(charts, config_.scenario.episode, config_.scenario.start_goal,
                                   spec_, p.n_envs, core::mix_seed(config_.seed, kEnvStream));
  nn::Rng init_rng(core::mix_seed(config_.seed, kInitStream));
  const auto actor_arch = actor_architecture(config_.network, spec_);
  const auto critic_arch = critic_architecture(config_.network, spec_);
  // CleanRL's layer_init: sqrt(2) hidden gain, 0.01 for the logits, 1 for the value.
  actor_.push_back(
      std::make_unique<nn::Network>(actor_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 0.01}));
  critic_.push_back(
      std::make_unique<nn::Network>(critic_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 1.0}));
  for (int t = 1; t < config_.threads; ++t) {
    actor_.push_back(std::make_unique<nn::Network>(actor_arch));
    critic_.push_back(std::make_unique<nn::Network>(critic_arch));
    actor_.back()->copy_from(*actor_[0]);
    critic_.back()->copy_from(*critic_[0]);
  }
  actor_opt_ = std::make_unique<nn::Adam>(actor_[0]->parameters(),
                                          nn::AdamOptions{p.actor_lr, 0.9, 0.999, 1e-5});
  critic_opt_ = std::make_unique<nn::Adam>(critic_[0]->parameters(),
                                           nn::AdamOptions{p.critic_lr, 0.9, 0.999, 1e-5});
  const int batch = p.batch();
  obs_.resize(spec_.input_dim(), batch);
  actions_.assign(static_cast<std::size_t>(batch), 0);
  logp_.assign(static_cast<std::size_t>(batch), 0.0f);
  values_ = rewards_ = dones_ = logp_;
}

PpoTrainer::~PpoTrainer() = default;

void PpoTrainer::rollout() {
  const auto t0 = Clock::now();
  const int n = envs_->size();
  nn::Network& actor = *actor_[0];
  nn::Network& critic = *critic_[0];
  nn::Categorical dist;
  for (int t = 0; t < config_.ppo.n_steps; ++t) {
    const auto base = static_cast<std::size_t>(t) * n;
    obs_.middleCols(static_cast<Eigen::Index>(base), n) = envs_->observations();
    dist.set_logits(actor.forward(envs_->observations()));
    const std::vector<int> actions = dist.sample(sample_rng_);
    const nn::Vector logp = dist.log_prob(actions);
    const nn::Matrix& value = critic.forward(envs_->observations());
    for (int e = 0; e < n; ++e) {
      actions_[base + e] = actions[static_cast<std::size_t>(e)];
      logp_[base + e] = logp[e];
      values_[base + e] = value(0, e);
    }
    envs_->step(actions);
    for (int e = 0; e < n; ++e) {
      rewards_[base + e] = static_cast<float>(envs_->rewards()[static_cast<std::size_t>(e)] *
                                              config_.ppo.reward_scale);
      dones_[base + e] = envs_->dones()[static_cast<std::size_t>(e)];
    }
    if (on_episode_) {
      for (const auto& s : envs_->finished()) on_episode_(s);
    }
    envs_->finished().clear();
  }
  const nn::Matrix& last = critic.forward(envs_->observations());
  std::vector<float> last_values(static_cast<std::size_t>(n));
  for (int e = 0; e < n; ++e) last_values[static_cast<std::size_t>(e)] = last(0, e);
  compute_gae(rewards_, values_, dones_, last_values, config_.ppo.n_steps, n, config_.ppo.gamma,
              config_.ppo.gae_lambda, advantages_, returns_);
  rollout_seconds_ = seconds_since(t0);
}

UpdateMetrics PpoTrainer::update() {
  const auto t0 = Clock::now();
  const auto& p = config_.ppo;
  const int batch = p.batch();
  const int mb_size = p.minibatch_size();
  const int threads = config_.threads;
  const long long num_updates = (config_.total_steps + batch - 1) / batch;

  UpdateMetrics m;
  m.update = update_index_;
  const double frac = p.anneal_lr ? 1.0 - static_cast<double>(update_index_) / num_updates : 1.0;
  m.actor_lr = frac * p.actor_lr;
  m.critic_lr = frac * p.critic_lr;
  actor_opt_->set_learning_rate(m.actor_lr);
  critic_opt_->set_learning_rate(m.critic_lr);

  std::vector<int> order(static_cast<std::size_t>(batch));
  core::Rng shuffle(core::mix_seed(shuffle_seed_, static_cast<std::uint64_t>(update_index_)));
  std::vector<Half> halves(static_cast<std::size_t>(threads));
  std::vector<float> mb_adv;
  int minibatch_count = 0;
  double kl_total = 0, clip_total = 0, policy_total = 0, value_total = 0, entropy_total = 0;

  auto run_half = [&](int w, const int* idx, int count, double normaliser, const float* adv) {
    Half& h = halves[static_cast<std::size_t>(w)];
    nn::Network& actor = *actor_[static_cast<std::size_t>(w)];
    nn::Network& critic = *critic_[static_cast<std::size_t>(w)];
    h.obs.resize(obs_.rows(), count);
    h.actions.resize(static_cast<std::size_t>(count));
    h.old_logp.resize(count);
    h.advantages.assign(adv, adv + count);
    h.returns.resize(1, count);
    for (int j = 0; j < count; ++j) {
      const auto i = static_cast<std::size_t>(idx[j]);
      h.obs.col(j) = obs_.col(idx[j]);
      h.actions[static_cast<std::size_t>(j)] = actions_[i];
      h.old_logp[j] = logp_[i];
      h.returns(0, j) = returns_[i];
    }
    h.dist.set_logits(actor.forward(h.obs));
    const nn::Vector new_logp = h.dist.log_prob(h.actions);
    const nn::Vector entropy = h.dist.entropy();
    const ClippedLoss cl =
        clipped_policy_loss(new_logp, h.old_logp, h.advantages, p.clip, normaliser);
    // Minimising -entropy_coef * mean(H): weight -entropy_coef / M per sample.
    const nn::Vector ent_weight =
        nn::Vector::Constant(count, static_cast<float>(-p.entropy_coef / normaliser));
    h.grad_logits = h.dist.log_prob_grad(h.actions, cl.grad) + h.dist.entropy_grad(ent_weight);
    actor.backward(h.grad_logits);
    const nn::Matrix& v = critic.forward(h.obs);
    // value_coef * 0.5 * mean((v - R)^2), as CleanRL's unclipped value loss.
    h.grad_value = (v - h.returns) * static_cast<float>(p.value_coef / normaliser);
    critic.backward(h.grad_value);
    h.policy_loss = cl.loss;
    h.value_loss_sum = 0.5 * static_cast<double>((v - h.returns).squaredNorm());
    h.entropy_sum = static_cast<double>(entropy.sum());
    h.kl_sum = cl.approx_kl_sum;
    h.clipped = cl.clipped;
  };

  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    for (int i = 0; i < batch; ++i) order[static_cast<std::size_t>(i)] = i;
    for (int i = batch - 1; i > 0; --i) {
      const auto j = static_cast<int>(shuffle.uniform_int(static_cast<std::uint64_t>(i) + 1));
      std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    }
    for (int start = 0; start + mb_size <= batch; start += mb_size) {
      const int* idx = order.data() + start;
      mb_adv.resize(static_cast<std::size_t>(mb_size));
      for (int j = 0; j < mb_size; ++j)
        mb_adv[static_cast<std::size_t>(j)] = advantages_[static_cast<std::size_t>(idx[j])];
      if (p.normalize_advantages) normalize_advantages(mb_adv);
      for (int w = 0; w < threads; ++w) {
        actor_[static_cast<std::size_t>(w)]->zero_grad();
        critic_[static_cast<std::size_t>(w)]->zero_grad();
      }
      const int split = threads == 2 ? mb_size / 2 : mb_size;
      if (threads == 2) {
        std::thread worker(run_half, 1, idx + split, mb_size - split, mb_size,
                           mb_adv.data() + split);
        run_half(0, idx, split, mb_size, mb_adv.data());
        worker.join();
        // Fixed reduction order: half 0 + half 1.
        for (auto* nets : {&actor_, &critic_}) {
          const auto& dst = (*nets)[0]->parameters();
          const auto& src = (*nets)[1]->parameters();
          for (std::size_t k = 0; k < dst.size(); ++k) *dst[k].grad += *src[k].grad;
        }
      } else {
        run_half(0, idx, split, mb_size, mb_adv.data());
      }
      m.actor_grad_norm = nn::clip_grad_norm(actor_[0]->parameters(), p.max_grad_norm);
      m.critic_grad_norm = nn::clip_grad_norm(critic_[0]->parameters(), p.max_grad_norm);
      actor_opt_->step();
      critic_opt_->step();
      for (int w = 1; w < threads; ++w) {
        actor_[static_cast<std::size_t>(w)]->copy_from(*actor_[0]);
        critic_[static_cast<std::size_t>(w)]->copy_from(*critic_[0]);
      }
      ++minibatch_count;
      double kl = 0, ent = 0, vl = 0, pl = 0;
      int clipped = 0;
      for (const Half& h : halves) {
        kl += h.kl_sum;
        ent += h.entropy_sum;
        vl += h.value_loss_sum;
        pl += h.policy_loss;
        clipped += h.clipped;
      }
      kl_total += kl / mb_size;
      clip_total += static_cast<double>(clipped) / mb_size;
      entropy_total += ent / mb_size;
      value_total += vl / mb_size;
      policy_total += pl;
    }
  }
  m.policy_loss = policy_total / minibatch_count;
  m.value_loss = value_total / minibatch_count;
  m.entropy = entropy_total / minibatch_count;
  m.approx_kl = kl_total / minibatch_count;
  m.clip_frac = clip_total / minibatch_count;
  m.explained_var = explained_variance(values_, returns_);
  m.rollout_seconds = rollout_seconds_;
  m.update_seconds = seconds_since(t0);
  m.steps_per_second = batch / std::max(1e-9, m.rollout_seconds + m.update_seconds);
  return m;
}

void PpoTrainer::train(const std::function<void(const UpdateMetrics&)>& on_update,
                       const std::function<void(const EpisodeStats&)>& on_episode) {
  on_episode_ = on_episode;
  const long long batch = config_.ppo.batch();
  const long long num_updates = (config_.total_steps + batch - 1) / batch;
  for (update_index_ = 0; update_index_ < num_updates; ++update_index_) {
    rollout();
    UpdateMetrics m = update();
    m.global_step = envs_->total_steps();
    if (on_update) on_update(m);
  }
}

}  // namespace usv::rl
