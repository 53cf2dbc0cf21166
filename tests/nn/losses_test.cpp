#include "usv/nn/losses.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace usv::nn {
namespace {

TEST(MseLoss, MatchesHandComputedValueAndGradient) {
  Eigen::MatrixXd prediction(1, 3), target(1, 3);
  prediction << 1, 2, 3;
  target << 0, 2, 5;
  Eigen::MatrixXd grad;
  // diffs (1, 0, -2): mean of squares 5/3; gradient 2 d / 3.
  EXPECT_DOUBLE_EQ(mse_loss(prediction, target, &grad), 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(grad(0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(grad(1), 0.0);
  EXPECT_DOUBLE_EQ(grad(2), -4.0 / 3.0);
}

TEST(HuberLoss, IsQuadraticInsideDeltaAndLinearOutside) {
  Eigen::MatrixXd prediction(1, 3), target = Eigen::MatrixXd::Zero(1, 3);
  prediction << 0.5, -3, 2;
  Eigen::MatrixXd grad;
  // delta 1: 0.125, 3 - 0.5 = 2.5, 2 - 0.5 = 1.5; mean 4.125 / 3.
  EXPECT_DOUBLE_EQ(huber_loss(prediction, target, 1.0, &grad), 4.125 / 3.0);
  EXPECT_DOUBLE_EQ(grad(0), 0.5 / 3.0);
  EXPECT_DOUBLE_EQ(grad(1), -1.0 / 3.0);
  EXPECT_DOUBLE_EQ(grad(2), 1.0 / 3.0);
  // delta 2: 0.125, 2 (3 - 1) = 4, 0.5 · 4 = 2.
  EXPECT_DOUBLE_EQ(huber_loss(prediction, target, 2.0), 6.125 / 3.0);
}

TEST(Losses, GradientsMatchFiniteDifferences) {
  Eigen::MatrixXd prediction = test::random_matrix(2, 5, 1, 2.0);
  const Eigen::MatrixXd target = test::random_matrix(2, 5, 2);
  Eigen::MatrixXd grad;
  mse_loss(prediction, target, &grad);
  EXPECT_TRUE(check_gradient([&] { return mse_loss(prediction, target); }, prediction.data(),
                             prediction.size(), grad.data())
                  .passed);
  huber_loss(prediction, target, 0.7, &grad);
  EXPECT_TRUE(check_gradient([&] { return huber_loss(prediction, target, 0.7); }, prediction.data(),
                             prediction.size(), grad.data())
                  .passed);
}

TEST(Losses, RejectMismatchedShapes) {
  EXPECT_THROW(mse_loss(Eigen::MatrixXd::Zero(1, 2).eval(), Eigen::MatrixXd::Zero(2, 1).eval()),
               std::invalid_argument);
}

}  // namespace
}  // namespace usv::nn
