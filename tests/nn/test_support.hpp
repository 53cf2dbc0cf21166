#pragma once

// Helpers shared by the nn tests: seeded random data and the finite-difference check of
// a layer's input and parameter gradients.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "usv/nn/gradient_check.hpp"
#include "usv/nn/init.hpp"
#include "usv/nn/layer.hpp"

namespace usv::nn::test {

inline Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed,
                                     double scale = 1.0) {
  Rng rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * standard_normal(rng);
  return m;
}

inline void randomise_parameters(ParameterList<double>& parameters, std::uint64_t seed) {
  Rng rng(seed);
  for (auto& p : parameters) {
    for (Eigen::Index i = 0; i < p.value->size(); ++i) {
      p.value->data()[i] = 0.5 * standard_normal(rng);
    }
  }
}

// Checks every input and parameter gradient of layer against central differences of
// loss = sum(projection ⊙ layer(input)); projection is random so no gradient entry can
// hide behind symmetry.
inline void expect_layer_gradients_match(LayerT<double>& layer, Eigen::MatrixXd input,
                                         std::uint64_t seed) {
  auto parameters = layer.parameters("");
  const Eigen::Index out_rows = layer.output_size(input.rows());
  const Eigen::MatrixXd projection = random_matrix(out_rows, input.cols(), seed + 1);
  auto loss = [&] { return layer.forward(input).cwiseProduct(projection).sum(); };

  for (auto& p : parameters) p.grad->setZero();
  layer.forward(input);
  const Eigen::MatrixXd input_grad = layer.backward(projection);
  ASSERT_EQ(input_grad.rows(), input.rows());
  ASSERT_EQ(input_grad.cols(), input.cols());

  const auto input_check = check_gradient(loss, input.data(), input.size(), input_grad.data());
  EXPECT_TRUE(input_check.passed) << "input gradient " << input_check.message;
  for (auto& p : parameters) {
    const TensorT<double> analytic = *p.grad;
    const auto check = check_gradient(loss, p.value->data(), p.value->size(), analytic.data());
    EXPECT_TRUE(check.passed) << p.name << " gradient " << check.message;
  }
}

}  // namespace usv::nn::test
