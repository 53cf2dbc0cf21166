#include "usv/eval/paired_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace usv::eval {
namespace {

TEST(McNemar, IsTheTwoSidedExactBinomialTailOfTheSplit) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(1, 1), 1.0);            // 2 x 3/4, capped
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 2.0 / 32, 1e-12);     // 2 x (1/2)^5
  EXPECT_NEAR(mcnemar_exact_p(10, 2), 2.0 * 79 / 4096, 1e-12);  // (1 + 12 + 66) / 2^12
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(2, 10), mcnemar_exact_p(10, 2));
  // Thousands of pairs: the tail in logs neither overflows nor gives NaN.
  EXPECT_NEAR(mcnemar_exact_p(2000, 2000), 1.0, 1e-9);
  EXPECT_LT(mcnemar_exact_p(900, 1100), 1e-5);
  EXPECT_THROW(mcnemar_exact_p(-1, 3), std::invalid_argument);
}

TEST(PairedComparison, CountsThePairsOnlyOneReachedAndDiffersPathsWhereBothDid) {
  const std::vector<EpisodeResult> a = {{true, 1.2}, {true, 1.0}, {true, 1.5}, {false, 0}, {false, 0}};
  const std::vector<EpisodeResult> b = {{true, 1.0}, {true, 1.0}, {false, 0}, {true, 1.1}, {false, 0}};
  const auto c = compare_paired(a, b);
  EXPECT_EQ(c.pairs, 5);
  EXPECT_EQ(c.both_reached, 2);
  EXPECT_EQ(c.only_first, 1);
  EXPECT_EQ(c.only_second, 1);
  EXPECT_DOUBLE_EQ(c.mcnemar_p, 1.0);
  EXPECT_NEAR(c.ratio_difference, 0.1, 1e-12);  // (0.2 + 0) / 2
  // Sample sd of {0.2, 0} is 0.1414; 1.96 x 0.1414 / sqrt(2) = 0.196.
  EXPECT_NEAR(c.ratio_difference_ci95, 0.196, 1e-9);
  const auto swapped = compare_paired(b, a);
  EXPECT_NEAR(swapped.ratio_difference, -0.1, 1e-12);
  EXPECT_THROW(compare_paired(a, {{true, 1.0}}), std::invalid_argument);
}

// SPL is compared over every pair: one planner that reaches a pair the other misses gains
// that pair's whole term, and shorter paths gain a little on every pair.
TEST(PairedComparison, DiffersSplOverEveryPair) {
  const std::vector<EpisodeResult> a = {{true, 1.25, 0.8}, {true, 1.0, 1.0}, {false, 0, 0}};
  const std::vector<EpisodeResult> b = {{true, 1.0, 1.0}, {false, 0, 0}, {false, 0, 0}};
  const auto c = compare_paired(a, b);
  EXPECT_NEAR(c.spl_difference, (-0.2 + 1.0 + 0.0) / 3, 1e-12);
  // Sample sd of {-0.2, 1, 0}: sqrt(((-0.4667)^2 + 0.7333^2 + 0.2667^2) / 2) = 0.6429.
  EXPECT_NEAR(c.spl_difference_ci95, 1.96 * 0.642910050732864 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(compare_paired(b, a).spl_difference, -c.spl_difference, 1e-12);
}

TEST(PairedComparison, EpisodeResultsTakeThePathRatioOfTheGoalsOnly) {
  EpisodeRecord goal, timeout;
  goal.outcome = core::Outcome::kGoal;
  goal.path_length_m = 1500;
  goal.optimal_length_m = 1000;
  timeout.outcome = core::Outcome::kTimeout;
  timeout.path_length_m = 9000;
  timeout.optimal_length_m = 1000;
  const auto r = episode_results({goal, timeout});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].reached);
  EXPECT_DOUBLE_EQ(r[0].path_ratio, 1.5);
  EXPECT_DOUBLE_EQ(r[0].spl, 1000.0 / 1500.0);
  EXPECT_FALSE(r[1].reached);
  EXPECT_EQ(r[1].spl, 0.0);
}

}  // namespace
}  // namespace usv::eval
