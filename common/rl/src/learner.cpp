#include "usv/rl/learner.hpp"

#include <stdexcept>

#include "usv/rl/dqn.hpp"
#include "usv/rl/ppo.hpp"
#include "usv/rl/sac.hpp"

namespace usv::rl {

void Learner::save_checkpoint(const std::string&, const nn::Metadata&) const {
  throw std::invalid_argument("this algorithm has no checkpoints (PPO has): run it without "
                              "--checkpoint-every and --resume");
}
void Learner::resume(const std::string& path) {
  throw std::invalid_argument("cannot resume from '" + path +
                              "': this algorithm has no checkpoints (PPO has)");
}

void Learner::init_from(const std::string& path) {
  throw std::invalid_argument("init_from '" + path +
                              "': this algorithm cannot start from a model yet (PPO can)");
}

std::unique_ptr<Learner> make_learner(const TrainConfig& config,
                                      const TrainingCharts& charts) {
  if (config.algorithm == "ppo") return std::make_unique<PpoLearner>(config, charts);
  if (config.algorithm == "dqn") return make_dqn_learner(config, charts);
  if (config.algorithm == "sac") return make_sac_learner(config, charts);
  throw std::invalid_argument("no learner for algorithm \"" + config.algorithm + "\"");
}

}  // namespace usv::rl
