#pragma once
// Convergence, defined once for every learner:
//
//   MA_k = mean return of episodes k-w+1 .. k (w = window; for k < w, of episodes 0..k),
//   F    = MA of the last episode (the final value),
//   band = fraction x (max_k MA_k - min_k MA_k), over the whole run,
//   the convergence step is the end step of the first episode k* such that
//   |MA_k - F| <= band for every k >= k*.
//
// It is the step after which the learning curve stays near where it finished. A run
// whose curve never moved (range 0) converges at its first episode.
#include <vector>

#include "usv/rl/vec_env.hpp"

namespace usv::rl {

std::vector<double> moving_average(const std::vector<double>& values, int window);

// -1 for no episodes.
long long convergence_step(const std::vector<EpisodeStats>& episodes, int window,
                           double band_fraction);

}  // namespace usv::rl
