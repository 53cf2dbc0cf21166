#include "usv/rl/ppo_math.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl {
namespace {

TEST(Gae, MatchesHandComputedValuesForOneEnv) {
  // gamma 0.9, lambda 0.8; V(s_2) = 2.
  // delta_1 = 2 + 0.9 * 2 - 1 = 2.8, A_1 = 2.8
  // delta_0 = 1 + 0.9 * 1 - 0.5 = 1.4, A_0 = 1.4 + 0.72 * 2.8 = 3.416
  std::vector<float> adv, ret;
  compute_gae({1, 2}, {0.5f, 1.0f}, {0, 0}, {2.0f}, 2, 1, 0.9, 0.8, adv, ret);
  EXPECT_NEAR(adv[1], 2.8, 1e-6);
  EXPECT_NEAR(adv[0], 3.416, 1e-6);
  EXPECT_NEAR(ret[0], 3.916, 1e-6);
  EXPECT_NEAR(ret[1], 3.8, 1e-6);
}

TEST(Gae, DoesNotBootstrapAcrossAnEpisodeEnd) {
  // The episode ends with step 0: delta_0 = 1 - 0.5, and A_1 does not flow back.
  std::vector<float> adv, ret;
  compute_gae({1, 2}, {0.5f, 1.0f}, {1, 0}, {2.0f}, 2, 1, 0.9, 0.8, adv, ret);
  EXPECT_NEAR(adv[0], 0.5, 1e-6);
  EXPECT_NEAR(adv[1], 2.8, 1e-6);
  // Ends on the last step: no bootstrap from last_values either.
  compute_gae({1, 2}, {0.5f, 1.0f}, {0, 1}, {2.0f}, 2, 1, 0.9, 0.8, adv, ret);
  EXPECT_NEAR(adv[1], 1.0, 1e-6);
  EXPECT_NEAR(adv[0], 1.4 + 0.72 * 1.0, 1e-6);
}

TEST(Gae, KeepsEnvsApartInTheStepMajorLayout) {
  // Two envs, index t * 2 + e. Env 0 as in the first test, env 1 all zeros except r.
  std::vector<float> adv, ret;
  compute_gae({1, 3, 2, 0}, {0.5f, 0, 1.0f, 0}, {0, 0, 0, 0}, {2.0f, 0.0f}, 2, 2, 0.9, 0.8, adv,
              ret);
  EXPECT_NEAR(adv[0], 3.416, 1e-6);
  EXPECT_NEAR(adv[2], 2.8, 1e-6);
  EXPECT_NEAR(adv[1], 3.0, 1e-6);
  EXPECT_NEAR(adv[3], 0.0, 1e-6);
}

TEST(Gae, RejectsBuffersOfTheWrongSize) {
  std::vector<float> adv, ret;
  EXPECT_THROW(compute_gae({1}, {0, 0}, {0, 0}, {0}, 2, 1, 0.9, 0.9, adv, ret),
               std::invalid_argument);
}

TEST(AdvantageNormalisation, SubtractsTheMeanBeforeDividingByTheStd) {
  // mean 2.5, unbiased std sqrt(5/3) = 1.2909944. The precedence bug a - mean / std
  // would give 1 - 1.936 = -0.936 for the first value.
  std::vector<float> a{1, 2, 3, 4};
  normalize_advantages(a);
  EXPECT_NEAR(a[0], -1.161895, 1e-5);
  EXPECT_NEAR(a[1], -0.387298, 1e-5);
  EXPECT_NEAR(a[2], 0.387298, 1e-5);
  EXPECT_NEAR(a[3], 1.161895, 1e-5);
}

TEST(AdvantageNormalisation, OnlyCentresASingleValue) {
  std::vector<float> a{5};
  normalize_advantages(a);
  EXPECT_EQ(a[0], 0.0f);
}

TEST(ClippedLoss, MatchesHandComputedLossGradientAndStatistics) {
  // Ratios 1.5, 0.5, 1.5, 1.1 with advantages 1, 1, -1, 2 and eps 0.2:
  //   max(-1.5, -1.2) = -1.2 (clipped: no gradient)
  //   max(-0.5, -0.8) = -0.5 (unclipped: d/dlogp = -0.5)
  //   max( 1.5,  1.2) =  1.5 (unclipped: +1.5)
  //   max(-2.2, -2.2) = -2.2 (inside the band: -2.2)
  // L = (-1.2 - 0.5 + 1.5 - 2.2) / 4 = -0.6
  nn::Vector new_logp(4), old_logp = nn::Vector::Zero(4);
  new_logp << std::log(1.5f), std::log(0.5f), std::log(1.5f), std::log(1.1f);
  const ClippedLoss l = clipped_policy_loss(new_logp, old_logp, {1, 1, -1, 2}, 0.2, 4.0);
  EXPECT_NEAR(l.loss, -0.6, 1e-6);
  EXPECT_NEAR(l.grad[0], 0.0, 1e-7);
  EXPECT_NEAR(l.grad[1], -0.5 / 4, 1e-6);
  EXPECT_NEAR(l.grad[2], 1.5 / 4, 1e-6);
  EXPECT_NEAR(l.grad[3], -2.2 / 4, 1e-6);
  EXPECT_EQ(l.clipped, 3);
  // (r - 1) - log r summed: 0.0945349 + 0.1931472 + 0.0945349 + 0.0046898
  EXPECT_NEAR(l.approx_kl_sum, 0.3869068, 1e-6);
}

TEST(ClippedLoss, GradientAgreesWithFiniteDifferencesAwayFromTheKinks) {
  nn::Vector logp(3), old_logp(3);
  logp << -0.3f, -1.2f, -2.0f;
  old_logp << -0.5f, -1.0f, -2.0f;
  const std::vector<float> adv{0.7f, -1.3f, 0.4f};
  const ClippedLoss l = clipped_policy_loss(logp, old_logp, adv, 0.3, 3.0);
  for (int i = 0; i < 3; ++i) {
    nn::Vector up = logp, down = logp;
    up[i] += 1e-3f;
    down[i] -= 1e-3f;
    const double fd = (clipped_policy_loss(up, old_logp, adv, 0.3, 3.0).loss -
                       clipped_policy_loss(down, old_logp, adv, 0.3, 3.0).loss) /
                      2e-3;
    EXPECT_NEAR(l.grad[i], fd, 1e-3) << "sample " << i;
  }
}

TEST(ExplainedVariance, IsOneForPerfectValuesAndZeroForAConstant) {
  EXPECT_NEAR(explained_variance({1, 2, 3}, {1, 2, 3}), 1.0, 1e-12);
  EXPECT_NEAR(explained_variance({2, 2, 2}, {1, 2, 3}), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(explained_variance({1, 1}, {4, 4})));
}

namespace {
// Softmax of each column, as nn::Categorical computes it.
nn::Matrix softmax(const nn::Matrix& logits) {
  nn::Matrix p = logits;
  for (Eigen::Index b = 0; b < p.cols(); ++b) {
    p.col(b) = (p.col(b).array() - p.col(b).maxCoeff()).exp();
    p.col(b) /= p.col(b).sum();
  }
  return p;
}
}  // namespace

TEST(OracleSetLoss, IsMinusTheLogOfTheSetsProbabilityAndCountsTheArgmaxInIt) {
  nn::Matrix probs(3, 3);
  probs << 0.5f, 0.2f, 0.1f,  //
      0.3f, 0.2f, 0.3f,       //
      0.2f, 0.6f, 0.6f;
  // Sample 0: moves {0, 1}, P = 0.8, its argmax (0) in the set; sample 1: {0}, P = 0.2,
  // its argmax (2) outside; sample 2: no move, adds nothing.
  const ImitationLoss l = oracle_set_loss(probs, {0b011, 0b001, 0}, 0.5);
  EXPECT_NEAR(l.loss, -std::log(0.8) - std::log(0.2), 1e-6);
  EXPECT_EQ(l.argmax_in_set, 1);
  // weight (p - q): sample 0's q = (0.625, 0.375, 0).
  EXPECT_NEAR(l.grad(0, 0), 0.5 * (0.5 - 0.625), 1e-6);
  EXPECT_NEAR(l.grad(1, 0), 0.5 * (0.3 - 0.375), 1e-6);
  EXPECT_NEAR(l.grad(2, 0), 0.5 * 0.2, 1e-6);
  EXPECT_EQ(l.grad.col(2).squaredNorm(), 0.0f);
  EXPECT_THROW(oracle_set_loss(probs, {1, 1}, 1.0), std::invalid_argument);
}

TEST(OracleSetLoss, GradientAgreesWithFiniteDifferencesOfTheLogits) {
  nn::Matrix logits(4, 2);
  logits << 0.3f, -1.0f,  //
      -0.7f, 0.4f,        //
      1.1f, 0.0f,         //
      0.2f, -0.5f;
  const std::vector<std::uint8_t> moves{0b0110, 0b1001};
  const double w = 0.7;
  const ImitationLoss l = oracle_set_loss(softmax(logits), moves, w);
  for (Eigen::Index b = 0; b < logits.cols(); ++b)
    for (Eigen::Index a = 0; a < logits.rows(); ++a) {
      nn::Matrix up = logits, down = logits;
      up(a, b) += 1e-3f;
      down(a, b) -= 1e-3f;
      const double fd = w *
                        (oracle_set_loss(softmax(up), moves, 1.0).loss -
                         oracle_set_loss(softmax(down), moves, 1.0).loss) /
                        2e-3;
      EXPECT_NEAR(l.grad(a, b), fd, 1e-3) << "action " << a << ", sample " << b;
    }
}

}  // namespace
}  // namespace usv::rl
