#include "usv/nn/linear.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace usv::nn {
namespace {

TEST(Linear, ComputesWeightTimesInputPlusBiasForEachColumn) {
  Linear layer(2, 3);
  layer.weight() << 1, 2, 3, 4, 5, 6;
  layer.bias() << 0.5f, -1, 2;
  Matrix input(2, 2);
  input << 1, -1, 2, 0;
  const Matrix& output = layer.forward(input);
  Matrix expected(3, 2);
  expected << 5.5f, -0.5f, 10, -4, 19, -3;
  EXPECT_TRUE(output.isApprox(expected)) << output;
}

TEST(Linear, InputAndParameterGradientsMatchFiniteDifferences) {
  LinearT<double> layer(5, 4);
  auto parameters = layer.parameters("");
  test::randomise_parameters(parameters, 7);
  test::expect_layer_gradients_match(layer, test::random_matrix(5, 3, 11), 13);
}

TEST(Linear, AccumulatesParameterGradientsUntilTheyAreZeroed) {
  LinearT<double> layer(3, 2);
  auto parameters = layer.parameters("");
  test::randomise_parameters(parameters, 1);
  const Eigen::MatrixXd input = test::random_matrix(3, 4, 2);
  const Eigen::MatrixXd grad = test::random_matrix(2, 4, 3);
  layer.forward(input);
  layer.backward(grad);
  const TensorT<double> once = layer.weight_grad();
  layer.forward(input);
  layer.backward(grad);
  EXPECT_TRUE(layer.weight_grad().isApprox(2.0 * once));
}

TEST(Linear, NamesItsParametersWithThePrefixAndTorchShapes) {
  Linear layer(5, 4);
  const auto parameters = layer.parameters("mlp.0.");
  ASSERT_EQ(parameters.size(), 2u);
  EXPECT_EQ(parameters[0].name, "mlp.0.weight");
  EXPECT_EQ(parameters[0].shape, (std::vector<std::int64_t>{4, 5}));
  EXPECT_EQ(parameters[1].name, "mlp.0.bias");
  EXPECT_EQ(parameters[1].shape, (std::vector<std::int64_t>{4}));
}

TEST(Linear, RejectsAnInputOfTheWrongSize) {
  Linear layer(3, 2);
  EXPECT_THROW(layer.forward(Matrix::Zero(4, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace usv::nn
