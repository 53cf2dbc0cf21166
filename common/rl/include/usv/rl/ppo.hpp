#pragma once
// PPO-Clip (Schulman et al. 2017) in the manner of CleanRL's ppo.py: a rollout of
// n_envs x n_steps, GAE, then `epochs` passes of shuffled minibatches with the clipped
// surrogate, an entropy bonus and a squared-error value loss. Unlike ppo.py the actor
// and critic are separate networks with separate Adam optimisers (the paper's Table 2
// learning rates), so each gets its own global-norm gradient clip.
//
// Threads: the actor and the critic share nothing in an update but the rollout and the
// minibatch order, so with threads = 2 each takes one thread for all its epochs, with no
// barrier between minibatches. Each network's arithmetic is the same either way, so a
// seed gives the same bytes with 1 thread and with 2.
#include <functional>
#include <memory>
#include <vector>

#include "usv/nn/adam.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/nn/network.hpp"
#include "usv/rl/learner.hpp"
#include "usv/rl/train_config.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {

// The two networks of the config (actor: 8 logits, head gain 0.01; critic: 1 value).
nn::Architecture actor_architecture(const NetworkConfig& net, const ObservationSpec& spec);
nn::Architecture critic_architecture(const NetworkConfig& net, const ObservationSpec& spec);

class PpoLearner : public Learner {
 public:
  PpoLearner(const TrainConfig& config, const TrainingCharts& charts);
  ~PpoLearner() override;

  // Runs until total_steps env steps (rounded up to whole batches). Each update's row
  // holds actor_lr, critic_lr, policy_loss, value_loss, entropy, approx_kl, clip_frac,
  // explained_var, actor_grad_norm and critic_grad_norm, named where update() makes it.
  void train(const std::function<void(const MetricsRow&)>& on_update,
             const std::function<void(const EpisodeStats&)>& on_episode) override;
  std::vector<nn::NamedNetwork> networks() const override;
  std::string policy_network() const override { return "actor"; }
  const ObservationSpec& spec() const override { return spec_; }
  long long planned_steps() const override;

  // Checkpoints (usv train --checkpoint-every, --resume): networks, both Adams, the
  // sampling stream and the updates done. Written between updates; a resumed run
  // restarts its envs at fresh episodes (their streams re-seeded from the update
  // index), so it is deterministic but not the bytes of an uninterrupted run.
  bool can_checkpoint() const override { return true; }
  void save_checkpoint(const std::string& path, const nn::Metadata& extra) const override;
  // Throws nn::ModelFileError naming the file for a missing, truncated or mismatched one.
  void resume(const std::string& path) override;
  void init_from(const std::string& path) override;
  int completed_updates() const { return completed_updates_; }

  const nn::Network& actor() const { return *actor_; }
  const nn::Network& critic() const { return *critic_; }

 private:
  struct ActorTotals;
  struct CriticTotals;
  void rollout();
  MetricsRow update();
  // One network's epochs x minibatches; `orders` holds each epoch's shuffled batch indices.
  void update_actor(const std::vector<int>& orders, ActorTotals& totals);
  void update_critic(const std::vector<int>& orders, CriticTotals& totals);

  TrainConfig config_;
  ObservationSpec spec_;
  std::unique_ptr<VecEnv> envs_;
  std::unique_ptr<nn::Network> actor_;
  std::unique_ptr<nn::Network> critic_;
  std::unique_ptr<nn::Adam> actor_opt_;
  std::unique_ptr<nn::Adam> critic_opt_;
  nn::Rng sample_rng_;
  std::uint64_t shuffle_seed_;
  int update_index_ = 0;
  int completed_updates_ = 0;  // updates done, including those before a resume
  int ranks_ = 1;              // processes of a data-parallel run (usv/parallel)
  const TrainingCharts* charts_ = nullptr;

  // Rollout buffers, index t * n_envs + e (observations: one column each).
  nn::Matrix obs_;
  std::vector<int> actions_;
  std::vector<std::uint8_t> oracle_moves_;  // PpoConfig::imitation_coef: VecEnv::oracle_moves
  bool imitates() const { return config_.ppo.imitation_coef > 0.0; }
  std::vector<std::uint8_t> tie_moves_;  // PpoConfig::route_ties: VecEnv::route_tie_moves
  long long route_agrees_ = 0;  // this rollout's states where the route's move is an oracle's
  std::vector<float> logp_, values_, rewards_, dones_, advantages_, returns_;
  double rollout_seconds_ = 0.0;
  std::function<void(const EpisodeStats&)> on_episode_;
};

}  // namespace usv::rl
