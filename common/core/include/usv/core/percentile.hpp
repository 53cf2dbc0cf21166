#pragma once
// The one percentile the project reports (decision latency in `usv eval`, the planner
// node's --stats, the simulator's loop stats, the benchmarks): the sample at rank
// floor(q * n) of the sorted samples, clamped to the last, so p50 of n samples is the
// (n/2)-th smallest and p99 of fewer than 100 samples is the largest.
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace usv::core {

// q in [0, 1]. Reorders `samples` (nth_element); throws on an empty set.
inline double percentile(std::vector<double>& samples, double q) {
  if (samples.empty()) throw std::invalid_argument("percentile of no samples");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("percentile: q must be in [0, 1]");
  const std::size_t n = samples.size();
  const auto k = std::min(n - 1, static_cast<std::size_t>(q * static_cast<double>(n)));
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
  return samples[k];
}

}  // namespace usv::core
