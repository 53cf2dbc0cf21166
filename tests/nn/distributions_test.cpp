#include "usv/nn/distributions.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace usv::nn {
namespace {

// logits (1, 2, 3): logsumexp = 3 + ln(1 + e^-1 + e^-2) = 3.40760596444438,
// p = (0.0900305732, 0.2447284711, 0.6652409558), H = 0.8323955818.
Eigen::MatrixXd one_two_three() {
  Eigen::MatrixXd logits(3, 1);
  logits << 1, 2, 3;
  return logits;
}

TEST(Categorical, LogProbAndEntropyMatchHandComputedValues) {
  CategoricalT<double> dist(one_two_three());
  EXPECT_NEAR(dist.log_prob({0})(0), -2.40760596444438, 1e-12);
  EXPECT_NEAR(dist.log_prob({2})(0), -0.40760596444438, 1e-12);
  EXPECT_NEAR(dist.probs()(1, 0), 0.2447284711, 1e-10);
  EXPECT_NEAR(dist.entropy()(0), 0.8323955818399389, 1e-12);
}

TEST(Categorical, GradientsMatchHandComputedValues) {
  CategoricalT<double> dist(one_two_three());
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  // d log p_0 / dz = onehot(0) - p
  const Eigen::MatrixXd g = dist.log_prob_grad({0}, one);
  EXPECT_NEAR(g(0, 0), 1 - 0.0900305732, 1e-10);
  EXPECT_NEAR(g(1, 0), -0.2447284711, 1e-10);
  EXPECT_NEAR(g(2, 0), -0.6652409558, 1e-10);
  // dH/dz_i = -p_i (log p_i + H)
  const Eigen::MatrixXd h = dist.entropy_grad(one);
  EXPECT_NEAR(h(0, 0), 0.14181709360981215, 1e-12);
  EXPECT_NEAR(h(1, 0), 0.14077035746963015, 1e-12);
  EXPECT_NEAR(h(2, 0), -0.28258745107944205, 1e-12);
}

TEST(Categorical, WeightedLogProbGradientMatchesFiniteDifferences) {
  Eigen::MatrixXd logits = test::random_matrix(5, 4, 1, 2.0);
  const std::vector<int> actions = {0, 4, 2, 2};
  const Eigen::VectorXd weights = test::random_matrix(4, 1, 2);
  const Eigen::MatrixXd analytic = CategoricalT<double>(logits).log_prob_grad(actions, weights);
  auto loss = [&] { return CategoricalT<double>(logits).log_prob(actions).dot(weights); };
  const auto result = check_gradient(loss, logits.data(), logits.size(), analytic.data());
  EXPECT_TRUE(result.passed) << result.message;
}

TEST(Categorical, WeightedEntropyGradientMatchesFiniteDifferences) {
  Eigen::MatrixXd logits = test::random_matrix(8, 3, 3, 2.0);
  const Eigen::VectorXd weights = test::random_matrix(3, 1, 4);
  const Eigen::MatrixXd analytic = CategoricalT<double>(logits).entropy_grad(weights);
  auto loss = [&] { return CategoricalT<double>(logits).entropy().dot(weights); };
  const auto result = check_gradient(loss, logits.data(), logits.size(), analytic.data());
  EXPECT_TRUE(result.passed) << result.message;
}

TEST(Categorical, StaysFiniteForHugeLogits) {
  Matrix logits(3, 1);
  logits << 1000, 0, -1000;
  Categorical dist(logits);
  EXPECT_FLOAT_EQ(dist.log_prob({0})(0), 0.0f);
  EXPECT_TRUE(std::isfinite(dist.entropy()(0)));
  EXPECT_TRUE(std::isfinite(dist.log_prob({2})(0)));
}

TEST(Categorical, SamplesFollowTheProbabilities) {
  Matrix logits(3, 1);
  logits << std::log(0.2f), std::log(0.3f), std::log(0.5f);
  Categorical dist(logits);
  Rng rng(42);
  int counts[3] = {0, 0, 0};
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) ++counts[dist.sample(rng)[0]];
  // Binomial standard deviation is at most ~0.0035 of the draws; allow 4 of them.
  EXPECT_NEAR(counts[0] / double(draws), 0.2, 0.014);
  EXPECT_NEAR(counts[1] / double(draws), 0.3, 0.014);
  EXPECT_NEAR(counts[2] / double(draws), 0.5, 0.014);
}

TEST(Categorical, SameSeedGivesTheSameSamples) {
  Categorical dist(test::random_matrix(8, 16, 5).cast<float>());
  Rng a(7), b(7);
  EXPECT_EQ(dist.sample(a), dist.sample(b));
}

TEST(Categorical, NeverSamplesAnImpossibleAction) {
  Matrix logits(3, 1);
  logits << 0, 0, -std::numeric_limits<float>::infinity();
  Categorical dist(logits);
  Rng rng(1);
  for (int i = 0; i < 2000; ++i) EXPECT_NE(dist.sample(rng)[0], 2);
}

TEST(Categorical, ArgmaxPicksTheMostProbableActionAndTheFirstOfTies) {
  Matrix logits(3, 2);
  logits << 0, 5, 2, 5, 1, 1;
  EXPECT_EQ(Categorical(logits).argmax(), (std::vector<int>{1, 0}));
}

TEST(Categorical, RejectsActionsOutsideTheRange) {
  Categorical dist(Matrix::Zero(3, 1));
  EXPECT_THROW(dist.log_prob({3}), std::out_of_range);
  EXPECT_THROW(dist.log_prob({-1}), std::out_of_range);
  EXPECT_THROW(dist.log_prob({0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace usv::nn
