#include "usv/rl/learner.hpp"

#include <stdexcept>

#include "usv/rl/dqn.hpp"
#include "usv/rl/ppo.hpp"
#include "usv/rl/sac.hpp"

namespace usv::rl {

namespace {

class PpoLearner : public Learner {
 public:
  PpoLearner(const TrainConfig& config, const TrainingCharts& charts)
      : trainer_(config, charts),
        steps_((config.total_steps + config.ppo.batch() - 1) / config.ppo.batch() *
               config.ppo.batch()) {}

  void train(const std::function<void(const MetricsRow&)>& on_update,
             const std::function<void(const EpisodeStats&)>& on_episode) override {
    trainer_.train(
        [&](const UpdateMetrics& m) {
          if (!on_update) return;
          MetricsRow row;
          row.update = m.update;
          row.global_step = m.global_step;
          row.values = {{"actor_lr", m.actor_lr},
                        {"critic_lr", m.critic_lr},
                        {"policy_loss", m.policy_loss},
                        {"value_loss", m.value_loss},
                        {"entropy", m.entropy},
                        {"approx_kl", m.approx_kl},
                        {"clip_frac", m.clip_frac},
                        {"explained_var", m.explained_var},
                        {"actor_grad_norm", m.actor_grad_norm},
                        {"critic_grad_norm", m.critic_grad_norm}};
          row.rollout_seconds = m.rollout_seconds;
          row.update_seconds = m.update_seconds;
          row.steps_per_second = m.steps_per_second;
          on_update(row);
        },
        on_episode);
  }
  std::vector<nn::NamedNetwork> networks() const override {
    return {{"actor", &trainer_.actor()}, {"critic", &trainer_.critic()}};
  }
  std::string policy_network() const override { return "actor"; }
  const ObservationSpec& spec() const override { return trainer_.spec(); }
  long long planned_steps() const override { return steps_; }
  bool can_checkpoint() const override { return true; }
  void save_checkpoint(const std::string& path, const nn::Metadata& metadata) const override {
    trainer_.save_checkpoint(path, metadata);
  }
  void resume(const std::string& path) override { trainer_.load_checkpoint(path); }

 private:
  PpoTrainer trainer_;
  long long steps_;
};

}  // namespace

void Learner::save_checkpoint(const std::string&, const nn::Metadata&) const {
  throw std::invalid_argument("this algorithm has no checkpoints (PPO has): run it without "
                              "--checkpoint-every and --resume");
}
void Learner::resume(const std::string& path) {
  throw std::invalid_argument("cannot resume from '" + path +
                              "': this algorithm has no checkpoints (PPO has)");
}

std::unique_ptr<Learner> make_learner(const TrainConfig& config,
                                      const TrainingCharts& charts) {
  if (config.algorithm == "ppo") return std::make_unique<PpoLearner>(config, charts);
  if (config.algorithm == "dqn") return make_dqn_learner(config, charts);
  if (config.algorithm == "sac") return make_sac_learner(config, charts);
  throw std::invalid_argument("no learner for algorithm \"" + config.algorithm + "\"");
}

}  // namespace usv::rl
