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
#include <string>
#include <vector>

#include "usv/rl/curve.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {

std::vector<double> moving_average(const std::vector<double>& values, int window);

// -1 for no episodes.
long long convergence_step(const std::vector<EpisodeStats>& episodes, int window,
                           double band_fraction);

// The learning curve as curve.png draws it: the moving mean of episode return over
// `window` = max(min_window, episodes / 150) episodes, one point per `stride` episodes (at most
// ~1,500 points). A long run over many charts has 10^5 episodes whose returns swing with the
// chart mix; with the convergence window alone its 900-pixel curve is a solid band. Each point
// is still the mean ending at that episode, so the series stays a step function of end steps.
struct ReturnCurve {
  CurveSeries series;
  int window = 0;
  std::size_t stride = 1;
};
ReturnCurve return_curve(const std::vector<EpisodeStats>& episodes, int min_window,
                         std::string label);

}  // namespace usv::rl
