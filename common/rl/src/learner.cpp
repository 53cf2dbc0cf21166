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

 private:
  PpoTrainer trainer_;
  long long steps_;
};

}  // namespace

std::unique_ptr<Learner> make_learner(const TrainConfig& config,
                                      const TrainingCharts& charts) {
  if (config.algorithm == "ppo") return std::make_unique<PpoLearner>(config, charts);
  if (config.algorithm == "dqn") return make_dqn_learner(config, charts);
  if (config.algorithm == "sac") return make_sac_learner(config, charts);
  throw std::invalid_argument("no learner for algorithm \"" + config.algorithm + "\"");
}

}  // namespace usv::rl
