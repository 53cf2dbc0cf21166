#include "usv/eval/paired_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace usv::eval {

std::vector<EpisodeResult> episode_results(const std::vector<EpisodeRecord>& episodes) {
  std::vector<EpisodeResult> out;
  out.reserve(episodes.size());
  for (const auto& e : episodes) {
    const bool reached = e.outcome == core::Outcome::kGoal && e.optimal_length_m > 0;
    out.push_back({reached, reached ? e.path_length_m / e.optimal_length_m : 0.0,
                   reached ? success_length_weight(e) : 0.0});
  }
  return out;
}

double mcnemar_exact_p(int b, int c) {
  if (b < 0 || c < 0) throw std::invalid_argument("mcnemar_exact_p: negative count");
  const int n = b + c;
  if (n == 0) return 1.0;
  // Sum the binomial tail in logs: n reaches thousands in a pooled suite.
  const int k_max = std::min(b, c);
  const double log_half_n = n * std::log(0.5);
  double tail = 0.0;
  for (int k = 0; k <= k_max; ++k) {
    const double log_choose = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
    tail += std::exp(log_choose + log_half_n);
  }
  return std::min(1.0, 2.0 * tail);
}

namespace {
// The mean of n values from their sum and sum of squares, and the half width of its 95 %
// confidence interval (normal approximation; 0 with fewer than 2 values).
void mean_and_ci95(double sum, double sum_sq, int n, double& mean, double& ci95) {
  mean = n > 0 ? sum / n : 0.0;
  ci95 = 0.0;
  if (n > 1) {
    const double variance = std::max(0.0, (sum_sq - n * mean * mean) / (n - 1));
    ci95 = 1.96 * std::sqrt(variance / n);
  }
}
}  // namespace

PairedComparison compare_paired(const std::vector<EpisodeResult>& first,
                                const std::vector<EpisodeResult>& second) {
  if (first.size() != second.size()) {
    throw std::invalid_argument("compare_paired: the runs have " + std::to_string(first.size()) +
                                " and " + std::to_string(second.size()) +
                                " episodes; a paired comparison needs the same pairs");
  }
  PairedComparison c;
  c.pairs = static_cast<int>(first.size());
  double sum = 0.0, sum_sq = 0.0, spl_sum = 0.0, spl_sum_sq = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const double spl_d = first[i].spl - second[i].spl;
    spl_sum += spl_d;
    spl_sum_sq += spl_d * spl_d;
    const bool a = first[i].reached, b = second[i].reached;
    if (a && b) {
      ++c.both_reached;
      const double d = first[i].path_ratio - second[i].path_ratio;
      sum += d;
      sum_sq += d * d;
    } else if (a) {
      ++c.only_first;
    } else if (b) {
      ++c.only_second;
    }
  }
  c.mcnemar_p = mcnemar_exact_p(c.only_first, c.only_second);
  mean_and_ci95(sum, sum_sq, c.both_reached, c.ratio_difference, c.ratio_difference_ci95);
  mean_and_ci95(spl_sum, spl_sum_sq, c.pairs, c.spl_difference, c.spl_difference_ci95);
  return c;
}

}  // namespace usv::eval
