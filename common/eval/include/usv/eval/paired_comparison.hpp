#pragma once
// Two planners run on the same seeded pairs, compared pair by pair. Pooled success rates
// hide what a researcher needs to call one planner better: on how many pairs only one of
// them reached the goal, whether that split is more than chance (McNemar's exact test),
// and how much longer one's paths are on the pairs both reached (the mean difference of
// path / optimum, with a 95 % confidence interval); and, over every pair, the difference
// of SPL, which weighs both at once. `usv suite` prints this against the suite's `baseline`.
#include <vector>

#include "usv/eval/episode_record.hpp"

namespace usv::eval {

// What a comparison needs of one episode.
struct EpisodeResult {
  bool reached = false;
  double path_ratio = 0.0;  // path_length_m / optimal_length_m when reached
  double spl = 0.0;         // success_length_weight(): optimal / path when reached, else 0
};

std::vector<EpisodeResult> episode_results(const std::vector<EpisodeRecord>& episodes);

struct PairedComparison {
  int pairs = 0;
  int both_reached = 0;
  int only_first = 0;   // pairs the first planner reached and the second did not
  int only_second = 0;
  // Two-sided exact binomial test of only_first against only_second (McNemar): the chance
  // of a split at least this uneven if either planner were as likely to be the one that fails.
  double mcnemar_p = 1.0;
  // Over the pairs both reached: the mean of (first's path ratio - second's), and the half
  // width of its 95 % confidence interval (normal approximation; 0 with fewer than 2 pairs).
  double ratio_difference = 0.0;
  double ratio_difference_ci95 = 0.0;
  // Over every pair: the mean of (first's SPL term - second's) and its 95 % half width, so
  // that a planner that reaches one pair less but sails shorter everywhere else can be
  // weighed against one that does the opposite.
  double spl_difference = 0.0;
  double spl_difference_ci95 = 0.0;
};

// Episode i of `first` and of `second` must be the same pair; throws std::invalid_argument
// when the two runs differ in length.
PairedComparison compare_paired(const std::vector<EpisodeResult>& first,
                                const std::vector<EpisodeResult>& second);

// min(1, 2 P(X <= min(b, c))) for X ~ Binomial(b + c, 1/2); 1 when b + c = 0.
double mcnemar_exact_p(int b, int c);

}  // namespace usv::eval
