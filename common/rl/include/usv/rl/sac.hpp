#pragma once
// Discrete SAC (Christodoulou 2019, "Soft Actor-Critic for Discrete Action Settings"),
// in the manner of CleanRL's sac_atari.py, over the vectorised envs:
//   - a categorical actor and twin Q networks over the 8 actions, with Polyak targets;
//   - exact expectations over actions instead of sampled ones:
//       V(s')  = sum_a pi(a|s') [min(Q1t, Q2t)(s', a) - alpha log pi(a|s')]
//       y      = r + gamma (1 - done) V(s');  critic loss MSE(Q1(s,a), y) + MSE(Q2(s,a), y)
//       actor  = mean_s sum_a pi(a|s) [alpha log pi(a|s) - min(Q1, Q2)(s, a)]
//   - automatic temperature: alpha = exp(log_alpha), loss
//       mean_s sum_a pi(a|s) [-alpha (log pi(a|s) + H_target)],  H_target = scale * log 8.
// Episodes that end (timeouts included) are not bootstrapped. Single-threaded.
#include <memory>

#include "usv/rl/learner.hpp"

namespace usv::rl {

std::unique_ptr<Learner> make_sac_learner(const TrainConfig& config,
                                          const TrainingCharts& charts);

}  // namespace usv::rl
