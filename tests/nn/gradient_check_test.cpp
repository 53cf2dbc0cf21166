#include "usv/nn/gradient_check.hpp"

#include <gtest/gtest.h>

#include "usv/nn/conv2d.hpp"
#include "usv/nn/linear.hpp"
#include "test_support.hpp"

namespace usv::nn {
namespace {

struct LinearFixture {
  LinearT<double> layer{4, 3};
  Eigen::MatrixXd input = test::random_matrix(4, 2, 1);
  Eigen::MatrixXd projection = test::random_matrix(3, 2, 2);
  TensorT<double> weight_grad;

  LinearFixture() {
    auto parameters = layer.parameters("");
    test::randomise_parameters(parameters, 3);
    layer.forward(input);
    layer.backward(projection);
    weight_grad = layer.weight_grad();
  }
  double loss() { return layer.forward(input).cwiseProduct(projection).sum(); }
};

TEST(GradientCheck, AcceptsTheCorrectGradient) {
  LinearFixture f;
  const auto result = check_gradient([&] { return f.loss(); }, f.layer.weight().data(),
                                     f.layer.weight().size(), f.weight_grad.data());
  EXPECT_TRUE(result.passed) << result.message;
  EXPECT_LT(result.worst_ratio, 0.1) << "the tolerance should have ample headroom";
}

TEST(GradientCheck, CatchesOneEntryPerturbedByOnePartInTenThousand) {
  LinearFixture f;
  f.weight_grad(1, 2) *= 1.0001;
  const auto result = check_gradient([&] { return f.loss(); }, f.layer.weight().data(),
                                     f.layer.weight().size(), f.weight_grad.data());
  EXPECT_FALSE(result.passed) << result.message;
  EXPECT_EQ(result.worst_index, 1 * 4 + 2) << "row-major index of entry (1, 2)";
}

TEST(GradientCheck, CatchesAGradientThatIsOffByAConstantFactor) {
  LinearFixture f;
  TensorT<double> doubled = 2.0 * f.weight_grad;
  const auto result = check_gradient([&] { return f.loss(); }, f.layer.weight().data(),
                                     f.layer.weight().size(), doubled.data());
  EXPECT_FALSE(result.passed);
}

TEST(GradientCheck, CatchesAConvGradientWithATransposedKernel) {
  // A classic im2col mistake: indexing the kernel as (kx, ky) instead of (ky, kx).
  Conv2dT<double> conv({1, 4, 4}, 1);
  auto parameters = conv.parameters("");
  test::randomise_parameters(parameters, 5);
  Eigen::MatrixXd input = test::random_matrix(16, 1, 6);
  const Eigen::MatrixXd projection = test::random_matrix(16, 1, 7);
  conv.forward(input);
  conv.backward(projection);
  TensorT<double> wrong = conv.weight_grad();
  for (int ky = 0; ky < 3; ++ky) {
    for (int kx = 0; kx < 3; ++kx) wrong(0, ky * 3 + kx) = conv.weight_grad()(0, kx * 3 + ky);
  }
  auto loss = [&] { return conv.forward(input).cwiseProduct(projection).sum(); };
  EXPECT_FALSE(check_gradient(loss, conv.weight().data(), 9, wrong.data()).passed);
  EXPECT_TRUE(check_gradient(loss, conv.weight().data(), 9, conv.weight_grad().data()).passed);
}

}  // namespace
}  // namespace usv::nn
