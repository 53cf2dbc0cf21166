#include "usv/rl/ppo.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <sstream>
#include <thread>

#include "usv/core/rng.hpp"
#include "usv/nn/clip.hpp"
#include "usv/nn/distributions.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/parallel/data_parallel.hpp"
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
    a.image = nn::ImageShape{spec.image_channels(), spec.image_side(), spec.image_side()};
    for (int c : net.conv_channels) a.conv_channels.push_back(c);
    a.conv.stride = net.conv_stride;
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

// What the actor's and the critic's passes over one update add up (sums over minibatches).
struct PpoLearner::ActorTotals {
  double policy_loss = 0, entropy = 0, approx_kl = 0, clip_frac = 0, last_grad_norm = 0;
  double imitation_loss = 0, oracle_agreement = 0;
};
struct PpoLearner::CriticTotals {
  double value_loss = 0, last_grad_norm = 0;
};

namespace {
// The run's seed as this rank's envs, sampling and minibatch order see it (the seed
// itself on rank 0 and without mpirun); the networks' initial weights use the seed as is.
std::uint64_t this_rank_seed(std::uint64_t seed) {
  return parallel::rank_seed(seed, parallel::World::get().rank());
}
}  // namespace

PpoLearner::PpoLearner(const TrainConfig& config, const TrainingCharts& charts)
    : config_(config),
      spec_(observation_spec_for(config, *charts.front().grid)),
      sample_rng_(core::mix_seed(this_rank_seed(config.seed), kSampleStream)),
      shuffle_seed_(core::mix_seed(this_rank_seed(config.seed), kShuffleStream)),
      charts_(&charts) {
  const auto& p = config_.ppo;
  // Over N ranks each rank takes 1/N of the steps (whole batches): an update averages N
  // batches' gradients.
  ranks_ = parallel::World::get().size();
  const long long batch = p.batch();
  const long long per_rank_batches = (config_.total_steps + batch * ranks_ - 1) / (batch * ranks_);
  config_.total_steps = per_rank_batches * batch;
  envs_ =
      std::make_unique<VecEnv>(charts, config_.scenario.episode, config_.scenario.start_goal, spec_,
                               p.n_envs, core::mix_seed(this_rank_seed(config_.seed), kEnvStream));
  envs_->set_shaping(config_.shaping);
  if (imitates()) envs_->enable_oracle();
  nn::Rng init_rng(core::mix_seed(config_.seed, kInitStream));
  const auto actor_arch = actor_architecture(config_.network, spec_);
  const auto critic_arch = critic_architecture(config_.network, spec_);
  // CleanRL's layer_init: sqrt(2) hidden gain, 0.01 for the logits, 1 for the value.
  actor_ =
      std::make_unique<nn::Network>(actor_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 0.01});
  critic_ =
      std::make_unique<nn::Network>(critic_arch, init_rng, nn::InitOptions{std::sqrt(2.0), 1.0});
  actor_opt_ = std::make_unique<nn::Adam>(actor_->parameters(),
                                          nn::AdamOptions{p.actor_lr, 0.9, 0.999, 1e-5});
  critic_opt_ = std::make_unique<nn::Adam>(critic_->parameters(),
                                           nn::AdamOptions{p.critic_lr, 0.9, 0.999, 1e-5});
  // Same seed, same weights on every rank; the broadcast makes that a fact, not a hope.
  parallel::World::get().broadcast_parameters(actor_->parameters());
  parallel::World::get().broadcast_parameters(critic_->parameters());
  const auto batch_size = static_cast<Eigen::Index>(batch);
  obs_.resize(spec_.input_dim(), batch_size);
  actions_.assign(static_cast<std::size_t>(batch), 0);
  if (imitates()) oracle_moves_.assign(static_cast<std::size_t>(batch), 0);
  if (config_.ppo.route_ties) {
    if (!spec_.memory() || !spec_.guided)
      throw std::invalid_argument("ppo.route_ties needs a guided belief observation");
    tie_moves_.assign(static_cast<std::size_t>(batch), 0xFF);
  }
  logp_.assign(static_cast<std::size_t>(batch), 0.0f);
  values_ = rewards_ = dones_ = logp_;
}

PpoLearner::~PpoLearner() = default;

std::vector<nn::NamedNetwork> PpoLearner::networks() const {
  return {{"actor", actor_.get()}, {"critic", critic_.get()}};
}

long long PpoLearner::planned_steps() const {
  const long long batch = config_.ppo.batch();
  return (config_.total_steps + batch - 1) / batch * batch * ranks_;
}

namespace {
// PpoConfig::route_ties: a move outside sample j's set gets a logit no softmax gives weight to,
// as the policy planner's shield does; `moves` holds each column's set as bits.
constexpr float kMaskedLogit = -1e9f;
void mask_logits(nn::Matrix& logits, const std::uint8_t* moves) {
  for (Eigen::Index j = 0; j < logits.cols(); ++j)
    for (int a = 0; a < core::kActionCount; ++a)
      if (((moves[j] >> a) & 1u) == 0) logits(a, j) = kMaskedLogit;
}
// The gradient of a masked logit is not the network's: the mask set it.
void mask_gradient(nn::Matrix& grad, const std::uint8_t* moves) {
  for (Eigen::Index j = 0; j < grad.cols(); ++j)
    for (int a = 0; a < core::kActionCount; ++a)
      if (((moves[j] >> a) & 1u) == 0) grad(a, j) = 0.0f;
}
}  // namespace

void PpoLearner::rollout() {
  const auto t0 = Clock::now();
  const int n = envs_->size();
  route_agrees_ = 0;
  nn::Network& actor = *actor_;
  nn::Network& critic = *critic_;
  nn::Categorical dist;
  for (int t = 0; t < config_.ppo.n_steps; ++t) {
    const auto base = static_cast<std::size_t>(t) * n;
    obs_.middleCols(static_cast<Eigen::Index>(base), n) = envs_->observations();
    if (config_.ppo.route_ties) {
      for (int e = 0; e < n; ++e) tie_moves_[base + e] = envs_->route_tie_moves(e);
      nn::Matrix logits = actor.forward(envs_->observations());
      mask_logits(logits, tie_moves_.data() + base);
      dist.set_logits(logits);
    } else {
      dist.set_logits(actor.forward(envs_->observations()));
    }
    const std::vector<int> actions = dist.sample(sample_rng_);
    const nn::Vector logp = dist.log_prob(actions);
    const nn::Matrix& value = critic.forward(envs_->observations());
    for (int e = 0; e < n; ++e) {
      actions_[base + e] = actions[static_cast<std::size_t>(e)];
      logp_[base + e] = logp[e];
      values_[base + e] = value(0, e);
      if (imitates()) {
        oracle_moves_[base + e] = envs_->oracle_moves(e);
        const int r = envs_->route_move(e);
        const bool route_is_an_oracle_move = r >= 0 && ((oracle_moves_[base + e] >> r) & 1u) != 0;
        if (route_is_an_oracle_move) ++route_agrees_;
      }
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

namespace {

// Copies the minibatch's observation columns out of the rollout buffer.
void gather_columns(const nn::Matrix& all, const int* idx, int count, nn::Matrix& out) {
  out.resize(all.rows(), count);
  for (int j = 0; j < count; ++j) out.col(j) = all.col(idx[j]);
}

// Calls fn(indices of one minibatch) for every minibatch of every epoch, in order; `orders`
// holds each epoch's shuffled batch indices. The actor's and the critic's passes share it.
void for_each_minibatch(const PpoConfig& p, const std::vector<int>& orders,
                        const std::function<void(const int*)>& fn) {
  const int batch = p.batch();
  const int mb_size = p.minibatch_size();
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    for (int start = 0; start + mb_size <= batch; start += mb_size) {
      fn(orders.data() + static_cast<std::size_t>(epoch) * batch + start);
    }
  }
}

}  // namespace

void PpoLearner::update_actor(const std::vector<int>& orders, ActorTotals& totals) {
  const auto& p = config_.ppo;
  const int mb_size = p.minibatch_size();
  nn::Matrix obs;
  std::vector<int> actions(static_cast<std::size_t>(mb_size));
  std::vector<std::uint8_t> oracle(imitates() ? static_cast<std::size_t>(mb_size) : 0);
  std::vector<std::uint8_t> ties(config_.ppo.route_ties ? static_cast<std::size_t>(mb_size) : 0);
  nn::Matrix logits;
  nn::Vector old_logp(mb_size);
  std::vector<float> adv(static_cast<std::size_t>(mb_size));
  nn::Categorical dist;
  // Minimising -entropy_coef * mean(H): weight -entropy_coef / M per sample.
  const nn::Vector ent_weight =
      nn::Vector::Constant(mb_size, static_cast<float>(-p.entropy_coef / mb_size));
  for_each_minibatch(p, orders, [&](const int* idx) {
    gather_columns(obs_, idx, mb_size, obs);
    for (int j = 0; j < mb_size; ++j) {
      const auto i = static_cast<std::size_t>(idx[j]);
      actions[static_cast<std::size_t>(j)] = actions_[i];
      old_logp[j] = logp_[i];
      adv[static_cast<std::size_t>(j)] = advantages_[i];
      if (imitates()) oracle[static_cast<std::size_t>(j)] = oracle_moves_[i];
      if (!ties.empty()) ties[static_cast<std::size_t>(j)] = tie_moves_[i];
    }
    if (p.normalize_advantages) normalize_advantages(adv);
    actor_->zero_grad();
    if (!ties.empty()) {
      logits = actor_->forward(obs);
      mask_logits(logits, ties.data());
      dist.set_logits(logits);
    } else {
      dist.set_logits(actor_->forward(obs));
    }
    const nn::Vector new_logp = dist.log_prob(actions);
    const ClippedLoss cl = clipped_policy_loss(new_logp, old_logp, adv, p.clip, mb_size);
    nn::Matrix grad = dist.log_prob_grad(actions, cl.grad) + dist.entropy_grad(ent_weight);
    if (imitates()) {
      const ImitationLoss il = oracle_set_loss(dist.probs(), oracle, p.imitation_coef / mb_size);
      grad += il.grad;
      totals.imitation_loss += il.loss / mb_size;
      totals.oracle_agreement += static_cast<double>(il.argmax_in_set) / mb_size;
    }
    if (!ties.empty()) mask_gradient(grad, ties.data());
    actor_->backward(grad);
    parallel::World::get().average_gradients(actor_->parameters());
    totals.last_grad_norm = nn::clip_grad_norm(actor_->parameters(), p.max_grad_norm);
    actor_opt_->step();
    totals.policy_loss += cl.loss;
    totals.entropy += static_cast<double>(dist.entropy().sum()) / mb_size;
    totals.approx_kl += cl.approx_kl_sum / mb_size;
    totals.clip_frac += static_cast<double>(cl.clipped) / mb_size;
  });
}

void PpoLearner::update_critic(const std::vector<int>& orders, CriticTotals& totals) {
  const auto& p = config_.ppo;
  const int mb_size = p.minibatch_size();
  nn::Matrix obs, returns(1, mb_size), grad_value;
  for_each_minibatch(p, orders, [&](const int* idx) {
    gather_columns(obs_, idx, mb_size, obs);
    for (int j = 0; j < mb_size; ++j) returns(0, j) = returns_[static_cast<std::size_t>(idx[j])];
    critic_->zero_grad();
    const nn::Matrix& v = critic_->forward(obs);
    // value_coef * 0.5 * mean((v - R)^2), as CleanRL's unclipped value loss.
    grad_value = (v - returns) * static_cast<float>(p.value_coef / mb_size);
    totals.value_loss += 0.5 * static_cast<double>((v - returns).squaredNorm()) / mb_size;
    critic_->backward(grad_value);
    parallel::World::get().average_gradients(critic_->parameters());
    totals.last_grad_norm = nn::clip_grad_norm(critic_->parameters(), p.max_grad_norm);
    critic_opt_->step();
  });
}

MetricsRow PpoLearner::update() {
  const auto t0 = Clock::now();
  const auto& p = config_.ppo;
  const int batch = p.batch();
  const long long num_updates = (config_.total_steps + batch - 1) / batch;

  const double frac = p.anneal_lr ? 1.0 - static_cast<double>(update_index_) / num_updates : 1.0;
  const double actor_lr = frac * p.actor_lr;
  const double critic_lr = frac * p.critic_lr;
  actor_opt_->set_learning_rate(actor_lr);
  critic_opt_->set_learning_rate(critic_lr);

  // Every epoch's shuffled order up front: the two passes read it, neither draws from it.
  std::vector<int> orders(static_cast<std::size_t>(p.epochs) * batch);
  core::Rng shuffle(core::mix_seed(shuffle_seed_, static_cast<std::uint64_t>(update_index_)));
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    int* order = orders.data() + static_cast<std::size_t>(epoch) * batch;
    for (int i = 0; i < batch; ++i) order[i] = i;
    for (int i = batch - 1; i > 0; --i) {
      const auto j = static_cast<int>(shuffle.uniform_int(static_cast<std::uint64_t>(i) + 1));
      std::swap(order[i], order[j]);
    }
  }

  ActorTotals actor_totals;
  CriticTotals critic_totals;
  // Over MPI both passes call collectives on one communicator, so they take turns.
  if (config_.threads >= 2 && ranks_ == 1) {
    std::exception_ptr critic_error;
    std::thread critic_thread([&] {
      try {
        update_critic(orders, critic_totals);
      } catch (...) {
        critic_error = std::current_exception();
      }
    });
    try {
      update_actor(orders, actor_totals);
    } catch (...) {
      critic_thread.join();
      throw;
    }
    critic_thread.join();
    if (critic_error) std::rethrow_exception(critic_error);
  } else {
    update_actor(orders, actor_totals);
    update_critic(orders, critic_totals);
  }

  const int minibatch_count = p.epochs * (batch / p.minibatch_size());
  MetricsRow m;
  m.update = update_index_;
  // Losses are means over every minibatch of the update; grad norms are the last one's.
  m.values = {{"actor_lr", actor_lr},
              {"critic_lr", critic_lr},
              {"policy_loss", actor_totals.policy_loss / minibatch_count},
              {"value_loss", critic_totals.value_loss / minibatch_count},
              {"entropy", actor_totals.entropy / minibatch_count},
              {"approx_kl", actor_totals.approx_kl / minibatch_count},
              {"clip_frac", actor_totals.clip_frac / minibatch_count},
              {"explained_var", explained_variance(values_, returns_)},
              {"actor_grad_norm", actor_totals.last_grad_norm},
              {"critic_grad_norm", critic_totals.last_grad_norm}};
  if (imitates()) {
    m.values.push_back({"imitation_loss", actor_totals.imitation_loss / minibatch_count});
    m.values.push_back({"oracle_agreement", actor_totals.oracle_agreement / minibatch_count});
    // The same share for the route channel's next move (0 without a route), over the rollout.
    m.values.push_back({"route_oracle_agreement", static_cast<double>(route_agrees_) / batch});
  }
  m.rollout_seconds = rollout_seconds_;
  m.update_seconds = seconds_since(t0);
  m.steps_per_second = batch / std::max(1e-9, m.rollout_seconds + m.update_seconds);
  return m;
}

void PpoLearner::train(const std::function<void(const MetricsRow&)>& on_update,
                       const std::function<void(const EpisodeStats&)>& on_episode) {
  on_episode_ = on_episode;
  const long long batch = config_.ppo.batch();
  const long long num_updates = (config_.total_steps + batch - 1) / batch;
  for (update_index_ = completed_updates_; update_index_ < num_updates; ++update_index_) {
    rollout();
    MetricsRow m = update();
    completed_updates_ = update_index_ + 1;
    m.global_step = envs_->total_steps() * ranks_;  // every rank steps as many
    if (on_update) on_update(m);
  }
}

}  // namespace usv::rl

namespace usv::rl {

namespace {
void put(nn::TensorMap& t, const std::string& key, const std::vector<float>& v) {
  t[key] = {{static_cast<std::int64_t>(v.size())}, v};
}
void put_adam(nn::TensorMap& t, nn::Metadata& meta, const std::string& name, const nn::Adam& adam) {
  const auto m = adam.first_moments();
  const auto v = adam.second_moments();
  for (std::size_t i = 0; i < m.size(); ++i) {
    put(t, name + ".m." + std::to_string(i), m[i]);
    put(t, name + ".v." + std::to_string(i), v[i]);
  }
  meta[name + ".steps"] = std::to_string(adam.step_count());
  meta[name + ".count"] = std::to_string(m.size());
}
const std::string& meta_at(const nn::SafetensorsFile& f, const std::string& key) {
  const auto it = f.metadata.find(key);
  if (it == f.metadata.end()) throw nn::ModelFileError(f.path, "checkpoint has no '" + key + "'");
  return it->second;
}
void load_adam(const nn::SafetensorsFile& f, const std::string& name, nn::Adam& adam) {
  const auto count = std::stoul(meta_at(f, name + ".count"));
  std::vector<std::vector<float>> m, v;
  auto tensor = [&](const std::string& key) -> const std::vector<float>& {
    const auto it = f.tensors.find(key);
    if (it == f.tensors.end())
      throw nn::ModelFileError(f.path, "checkpoint has no tensor '" + key + "'");
    return it->second.values;
  };
  for (std::size_t i = 0; i < count; ++i) {
    m.push_back(tensor(name + ".m." + std::to_string(i)));
    v.push_back(tensor(name + ".v." + std::to_string(i)));
  }
  try {
    adam.restore(m, v, std::stoll(meta_at(f, name + ".steps")));
  } catch (const std::invalid_argument& e) {
    throw nn::ModelFileError(f.path, std::string("optimiser ") + name + ": " + e.what());
  }
}
}  // namespace

void PpoLearner::save_checkpoint(const std::string& path, const nn::Metadata& extra) const {
  // The networks go through the model-file writer (architecture checked on load); the
  // optimiser state and counters beside them in a second file, written first, so a
  // kill between the two renames leaves a pair whose update counts disagree (refused).
  nn::TensorMap t;
  nn::Metadata meta = extra;
  put_adam(t, meta, "adam_actor", *actor_opt_);
  put_adam(t, meta, "adam_critic", *critic_opt_);
  std::ostringstream rng;
  rng << sample_rng_;
  meta["sample_rng"] = rng.str();
  meta["completed_updates"] = std::to_string(completed_updates_);
  meta["global_step"] = std::to_string(envs_->total_steps() * ranks_);
  meta["ranks"] = std::to_string(ranks_);
  nn::save_safetensors(path + ".optimizer.tmp", t, meta);
  nn::Metadata net_meta = extra;
  net_meta["completed_updates"] = meta["completed_updates"];
  net_meta["global_step"] = meta["global_step"];
  nn::save_networks(path + ".tmp", {{"actor", actor_.get()}, {"critic", critic_.get()}}, net_meta);
  std::filesystem::rename(path + ".optimizer.tmp", path + ".optimizer");
  std::filesystem::rename(path + ".tmp", path);
}

void PpoLearner::resume(const std::string& path) {
  const auto nets = nn::load_safetensors(path);
  const auto opt = nn::load_safetensors(path + ".optimizer");
  const std::string updates = meta_at(nets, "completed_updates");
  if (meta_at(opt, "completed_updates") != updates) {
    throw nn::ModelFileError(path, "the optimiser file '" + path + ".optimizer' is of update " +
                                       meta_at(opt, "completed_updates") +
                                       ", the networks of update " + updates +
                                       " (a checkpoint cut short)");
  }
  // An update's steps and the learning-rate schedule are counted in updates of N ranks'
  // batches, so a run continues on as many ranks as it ran on (older checkpoints: one).
  const auto ranks_at = opt.metadata.find("ranks");
  const std::string ranks = ranks_at == opt.metadata.end() ? "1" : ranks_at->second;
  if (ranks != std::to_string(ranks_)) {
    throw std::invalid_argument("--resume: the checkpoint '" + path + "' is of a run on " + ranks +
                                " rank(s); this one has " + std::to_string(ranks_) +
                                ": resume it " +
                                (ranks == "1" ? std::string("as one process, without mpirun")
                                              : "with mpirun -np " + ranks));
  }
  nn::load_parameters(nets, "actor", *actor_);
  nn::load_parameters(nets, "critic", *critic_);
  load_adam(opt, "adam_actor", *actor_opt_);
  load_adam(opt, "adam_critic", *critic_opt_);
  std::istringstream rng(meta_at(opt, "sample_rng"));
  rng >> sample_rng_;
  if (!rng) throw nn::ModelFileError(path + ".optimizer", "bad sample_rng state");
  completed_updates_ = std::stoi(updates);
  const long long steps = std::stoll(meta_at(opt, "global_step"));
  // Fresh episodes from streams of their own, so the resumed part does not replay the
  // first part's start/goal pairs.
  const auto& p = config_.ppo;
  const std::uint64_t seed = this_rank_seed(config_.seed);
  envs_ = std::make_unique<VecEnv>(*charts_, config_.scenario.episode, config_.scenario.start_goal,
                                   spec_, p.n_envs,
                                   core::mix_seed(core::mix_seed(seed, kEnvStream),
                                                  static_cast<std::uint64_t>(completed_updates_)));
  envs_->set_shaping(config_.shaping);
  if (imitates()) envs_->enable_oracle();
  envs_->set_total_steps(steps / ranks_);
  // The checkpoint holds rank 0's sampling stream; the other ranks start fresh ones.
  if (parallel::World::get().rank() > 0)
    sample_rng_ = nn::Rng(core::mix_seed(core::mix_seed(seed, kSampleStream),
                                         static_cast<std::uint64_t>(completed_updates_)));
}

void PpoLearner::init_from(const std::string& path) {
  // observation_spec_for gave this learner the model's observation when the config
  // names it; a model given here directly must see what this learner sees.
  // chart_prior and the route's settings are no network inputs: a model may continue with
  // others.
  const auto model = nn::load_safetensors(path);
  const ObservationSpec theirs =
      with_input_free_settings_of(observation_spec_of(model, path), spec_);
  if (!(theirs == spec_)) {
    throw nn::ModelFileError(path, "the model sees " + to_json(theirs).dump() +
                                       ", this config's observation is " + to_json(spec_).dump());
  }
  nn::load_parameters(model, "actor", *actor_);
  nn::load_parameters(model, "critic", *critic_);
}

}  // namespace usv::rl
