#include "usv/rl/summary.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl {

std::vector<double> moving_average(const std::vector<double>& values, int window) {
  std::vector<double> out(values.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= static_cast<std::size_t>(window)) sum -= values[i - static_cast<std::size_t>(window)];
    out[i] =
        sum / static_cast<double>(std::min<std::size_t>(i + 1, static_cast<std::size_t>(window)));
  }
  return out;
}

long long convergence_step(const std::vector<EpisodeStats>& episodes, int window,
                           double band_fraction) {
  if (episodes.empty()) return -1;
  std::vector<double> returns;
  returns.reserve(episodes.size());
  for (const auto& e : episodes) returns.push_back(e.episode_return);
  const auto ma = moving_average(returns, window);
  const double final_value = ma.back();
  const auto [lo, hi] = std::minmax_element(ma.begin(), ma.end());
  const double band = band_fraction * (*hi - *lo);
  std::size_t k = ma.size();
  while (k > 0 && std::abs(ma[k - 1] - final_value) <= band) --k;
  return episodes[std::min(k, ma.size() - 1)].end_step;
}

ReturnCurve return_curve(const std::vector<EpisodeStats>& episodes, int min_window,
                         std::string label) {
  ReturnCurve out;
  out.series.label = std::move(label);
  const std::size_t n = episodes.size();
  out.window = std::max<int>(min_window, static_cast<int>(n / 150));
  out.stride = std::max<std::size_t>(1, n / 1500);
  std::vector<double> returns;
  returns.reserve(n);
  for (const auto& e : episodes) returns.push_back(e.episode_return);
  const auto ma = moving_average(returns, out.window);
  for (std::size_t i = 0; i < n; ++i) {
    // Every stride-th episode and the last, so the curve ends where the run ended.
    if (i % out.stride != out.stride - 1 && i + 1 != n) continue;
    out.series.steps.push_back(static_cast<double>(episodes[i].end_step));
    out.series.values.push_back(ma[i]);
  }
  return out;
}

}  // namespace usv::rl
