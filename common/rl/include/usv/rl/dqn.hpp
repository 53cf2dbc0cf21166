#pragma once
// DQN (Mnih et al. 2015) in the manner of CleanRL's dqn.py, over the vectorised envs:
// a uniform replay buffer, an epsilon-greedy schedule (linear from epsilon_start to
// epsilon_end over exploration_fraction of the run), a target network synced every
// target_update_interval env steps (tau 1: hard copy; < 1: Polyak), Huber loss on the
// taken action's Q value, and the Double-DQN target (van Hasselt et al. 2016) as an
// option: y = r + gamma (1 - done) Q_target(s', argmax_a Q(s', a)).
// Episodes that end (timeouts included) are not bootstrapped, as in the PPO trainer.
// Single-threaded: its gradient batches are small, so a second thread would not pay.
#include <memory>

#include "usv/rl/learner.hpp"

namespace usv::rl {

std::unique_ptr<Learner> make_dqn_learner(const TrainConfig& config,
                                          const TrainingCharts& charts);

}  // namespace usv::rl
