#include "usv/core/percentile.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace usv::core {
namespace {

TEST(Percentile, IsTheSampleAtRankFloorQTimesNOfTheSortedSamples) {
  std::vector<double> v;
  for (int i = 200; i >= 1; --i) v.push_back(i);  // 1..200, reversed
  EXPECT_EQ(percentile(v, 0.5), 101.0);            // rank 100
  EXPECT_EQ(percentile(v, 0.99), 199.0);           // rank 198
  EXPECT_EQ(percentile(v, 0.0), 1.0);
  EXPECT_EQ(percentile(v, 1.0), 200.0);            // clamped to the last
}

TEST(Percentile, OfFewerThanAHundredSamplesP99IsTheLargest) {
  std::vector<double> v = {3, 1, 2};
  EXPECT_EQ(percentile(v, 0.99), 3.0);
  EXPECT_EQ(percentile(v, 0.5), 2.0);
}

TEST(Percentile, RejectsNoSamplesAndAQOutsideZeroToOne) {
  std::vector<double> none;
  EXPECT_THROW(percentile(none, 0.5), std::invalid_argument);
  std::vector<double> v = {1};
  EXPECT_THROW(percentile(v, 1.5), std::invalid_argument);
  EXPECT_THROW(percentile(v, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace usv::core
