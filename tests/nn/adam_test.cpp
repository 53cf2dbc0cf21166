#include "usv/nn/adam.hpp"

#include <gtest/gtest.h>

#include "usv/nn/clip.hpp"

namespace usv::nn {
namespace {

struct OneParameter {
  TensorT<double> value = TensorT<double>::Constant(1, 1, 1.0);
  TensorT<double> grad = TensorT<double>::Zero(1, 1);
  ParameterList<double> list() { return {{"p", {1}, &value, &grad}}; }
};

// p = 1, lr 0.1, betas (0.9, 0.999), gradients 0.5 then -1.
// Step 1: m = 0.05, v = 0.00025, m̂ = 0.5, v̂ = 0.25, p = 1 - 0.1 · 0.5 / (0.5 + eps).
// Step 2: m = -0.055, v = 0.00124975, m̂ = -0.289473684, v̂ = 0.625187594,
//         p += 0.1 · 0.289473684 / (0.790688... + eps).
TEST(Adam, FirstTwoStepsMatchHandComputedValues) {
  OneParameter p;
  AdamT<double> adam(p.list(), {0.1, 0.9, 0.999, 1e-8});
  p.grad(0, 0) = 0.5;
  adam.step();
  EXPECT_NEAR(p.value(0, 0), 0.900000002, 1e-12);
  p.grad(0, 0) = -1.0;
  adam.step();
  EXPECT_NEAR(p.value(0, 0), 0.9366103542405654, 1e-12);
  EXPECT_EQ(adam.step_count(), 2);
}

TEST(Adam, AddsEpsToTheSquareRootOfTheSecondMoment) {
  // With a large eps the two conventions differ visibly: sqrt(v̂) + eps gives
  // 1 - 0.1 · 0.5 / 0.6 = 0.91666..., sqrt(v̂ + eps) would give 0.91548...
  OneParameter p;
  AdamT<double> adam(p.list(), {0.1, 0.9, 0.999, 0.1});
  p.grad(0, 0) = 0.5;
  adam.step();
  EXPECT_NEAR(p.value(0, 0), 1.0 - 0.1 * 0.5 / 0.6, 1e-12);
  p.grad(0, 0) = -1.0;
  adam.step();
  EXPECT_NEAR(p.value(0, 0), 0.9491666742648452, 1e-12);
}

TEST(Adam, FloatInstantiationTakesTheSameFirstStep) {
  TensorT<float> value = TensorT<float>::Constant(2, 2, 1.0f);
  TensorT<float> grad = TensorT<float>::Constant(2, 2, 0.5f);
  Adam adam({{"w", {2, 2}, &value, &grad}}, {0.1, 0.9, 0.999, 1e-8});
  adam.step();
  EXPECT_FLOAT_EQ(value(1, 0), 0.9f);
  adam.zero_grad();
  EXPECT_EQ(grad.sum(), 0.0f);
}

TEST(Adam, UsesTheNewLearningRateAfterItIsSet) {
  OneParameter p;
  AdamT<double> adam(p.list(), {0.1, 0.9, 0.999, 0.0});
  adam.set_learning_rate(0.01);
  p.grad(0, 0) = 2.0;
  adam.step();
  EXPECT_NEAR(p.value(0, 0), 0.99, 1e-12);  // first step moves by exactly lr · sign(g)
}

TEST(ClipGradNorm, ScalesAllGradientsToTheMaxNormWhenAboveIt) {
  TensorT<double> a_value(1, 2), a_grad(1, 2), b_value(1, 1), b_grad(1, 1);
  a_grad << 3, 4;
  b_grad << 12;
  ParameterList<double> list = {{"a", {2}, &a_value, &a_grad}, {"b", {1}, &b_value, &b_grad}};
  // Global norm sqrt(9 + 16 + 144) = 13; coefficient 6.5 / (13 + 1e-6).
  EXPECT_DOUBLE_EQ(global_grad_norm(list), 13.0);
  EXPECT_DOUBLE_EQ(clip_grad_norm(list, 6.5), 13.0);
  const double c = 6.5 / (13.0 + 1e-6);
  EXPECT_DOUBLE_EQ(a_grad(0, 0), 3 * c);
  EXPECT_DOUBLE_EQ(a_grad(0, 1), 4 * c);
  EXPECT_DOUBLE_EQ(b_grad(0, 0), 12 * c);
  EXPECT_NEAR(global_grad_norm(list), 6.5, 1e-6);
}

TEST(ClipGradNorm, LeavesGradientsBelowTheMaxNormUnchanged) {
  TensorT<double> value(1, 2), grad(1, 2);
  grad << 3, 4;
  ParameterList<double> list = {{"a", {2}, &value, &grad}};
  EXPECT_DOUBLE_EQ(clip_grad_norm(list, 10.0), 5.0);
  EXPECT_EQ(grad(0, 0), 3.0);
  EXPECT_EQ(grad(0, 1), 4.0);
}

}  // namespace
}  // namespace usv::nn
