#include "usv/nn/init.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace usv::nn {
namespace {

TEST(OrthogonalInit, GivesOrthonormalColumnsTimesGainForATallMatrix) {
  TensorT<double> w(64, 16);
  Rng rng(1);
  orthogonal_init(w, 2.0, rng);
  const Eigen::MatrixXd wtw = w.transpose() * w;
  EXPECT_TRUE(wtw.isApprox(4.0 * Eigen::MatrixXd::Identity(16, 16), 1e-12)) << wtw;
}

TEST(OrthogonalInit, GivesOrthonormalRowsTimesGainForAWideMatrix) {
  // A conv weight [16, 3, 3, 3] is viewed as 16 × 27.
  Tensor w(16, 27);
  Rng rng(2);
  orthogonal_init(w, std::sqrt(2.0), rng);
  const Eigen::MatrixXf wwt = w * w.transpose();
  EXPECT_TRUE(wwt.isApprox(2.0f * Eigen::MatrixXf::Identity(16, 16), 1e-5f)) << wwt;
}

TEST(OrthogonalInit, GivesAnOrthogonalSquareMatrix) {
  TensorT<double> w(8, 8);
  Rng rng(3);
  orthogonal_init(w, 1.0, rng);
  EXPECT_TRUE((w.transpose() * w).isApprox(Eigen::MatrixXd::Identity(8, 8), 1e-12));
  EXPECT_TRUE((w * w.transpose()).isApprox(Eigen::MatrixXd::Identity(8, 8), 1e-12));
}

TEST(OrthogonalInit, SameSeedGivesTheSameBytesAndAnotherSeedDoesNot) {
  Tensor a(64, 144), b(64, 144), c(64, 144);
  Rng ra(99), rb(99), rc(100);
  orthogonal_init(a, 1.0, ra);
  orthogonal_init(b, 1.0, rb);
  orthogonal_init(c, 1.0, rc);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.size()), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), sizeof(float) * a.size()), 0);
}

TEST(Random, UniformDrawsLieInTheUnitIntervalWithTheRightMean) {
  Rng rng(5);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Random, NormalDrawsHaveZeroMeanAndUnitVariance) {
  Rng rng(6);
  double sum = 0, sum_sq = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.015);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.02);
}

TEST(Random, TheEngineSequenceIsTheStandardOne) {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  Rng rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
}

}  // namespace
}  // namespace usv::nn
