#include "usv/nn/activations.hpp"

#include <gtest/gtest.h>

#include "usv/nn/reshape.hpp"
#include "test_support.hpp"

namespace usv::nn {
namespace {

// Inputs at least 0.1 away from ReLU's kink, so central differences never straddle it.
Eigen::MatrixXd away_from_zero(Eigen::MatrixXd m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    double& x = m.data()[i];
    if (std::abs(x) < 0.1) x = x < 0 ? -0.1 - x : 0.1 + x;
  }
  return m;
}

TEST(Relu, ZeroesNegativeInputsAndPassesPositiveOnes) {
  Relu relu;
  Matrix input(4, 1);
  input << -2, 0, 0.5f, 3;
  Matrix expected(4, 1);
  expected << 0, 0, 0.5f, 3;
  EXPECT_EQ(relu.forward(input), expected);
  Matrix grad = Matrix::Ones(4, 1);
  Matrix expected_grad(4, 1);
  expected_grad << 0, 0, 1, 1;
  EXPECT_EQ(relu.backward(grad), expected_grad);
}

TEST(Relu, InputGradientMatchesFiniteDifferences) {
  ReluT<double> relu;
  test::expect_layer_gradients_match(relu, away_from_zero(test::random_matrix(6, 3, 1)), 2);
}

TEST(Tanh, InputGradientMatchesFiniteDifferences) {
  TanhT<double> tanh_layer;
  test::expect_layer_gradients_match(tanh_layer, test::random_matrix(6, 3, 3), 4);
}

TEST(Tanh, HasDerivativeOneMinusTanhSquared) {
  Tanh tanh_layer;
  Matrix input(1, 1);
  input << 0.5f;
  tanh_layer.forward(input);
  const float t = std::tanh(0.5f);
  EXPECT_FLOAT_EQ(tanh_layer.backward(Matrix::Ones(1, 1))(0, 0), 1 - t * t);
}

TEST(Activation, ParsesItsNamesAndRejectsOthers) {
  EXPECT_EQ(activation_from_string("relu"), Activation::relu);
  EXPECT_EQ(activation_from_string("tanh"), Activation::tanh);
  EXPECT_EQ(to_string(Activation::tanh), "tanh");
  EXPECT_THROW(activation_from_string("sigmoid"), std::invalid_argument);
}

TEST(Flatten, PassesChannelMajorImagesThroughUnchanged) {
  FlattenT<double> flatten({2, 3, 2});
  test::expect_layer_gradients_match(flatten, test::random_matrix(12, 2, 5), 6);
  const Eigen::MatrixXd input = test::random_matrix(12, 2, 7);
  EXPECT_EQ(flatten.forward(input), input);
  EXPECT_THROW(flatten.forward(Eigen::MatrixXd::Zero(11, 1)), std::invalid_argument);
}

TEST(Concat, StacksImageFeaturesAboveScalarsAndSplitsTheGradientBack) {
  ConcatT<double> concat;
  const Eigen::MatrixXd image = test::random_matrix(4, 3, 8);
  const Eigen::MatrixXd scalars = test::random_matrix(2, 3, 9);
  const Eigen::MatrixXd& output = concat.forward(image, scalars);
  ASSERT_EQ(output.rows(), 6);
  EXPECT_EQ(output.topRows(4), image);
  EXPECT_EQ(output.bottomRows(2), scalars);

  // loss = sum(R ⊙ concat(a, b)) so dL/da and dL/db are the matching blocks of R, which
  // the finite-difference check confirms without trusting that reasoning.
  const Eigen::MatrixXd projection = test::random_matrix(6, 3, 10);
  concat.backward(projection);
  const Eigen::MatrixXd grad_image = concat.grad_first();
  const Eigen::MatrixXd grad_scalars = concat.grad_second();
  Eigen::MatrixXd a = image, b = scalars;
  auto loss = [&] { return concat.forward(a, b).cwiseProduct(projection).sum(); };
  EXPECT_TRUE(check_gradient(loss, a.data(), a.size(), grad_image.data()).passed);
  EXPECT_TRUE(check_gradient(loss, b.data(), b.size(), grad_scalars.data()).passed);
}

TEST(Concat, RejectsInputsWithDifferentBatchSizes) {
  Concat concat;
  EXPECT_THROW(concat.forward(Matrix::Zero(2, 3), Matrix::Zero(2, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace usv::nn
