#include "usv/nn/network.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "test_support.hpp"

namespace usv::nn {
namespace {

Architecture image_and_scalars(Activation activation) {
  Architecture a;
  a.image = ImageShape{2, 5, 4};
  a.conv_channels = {3, 4};
  a.scalar_dim = 3;
  a.hidden = {6, 5};
  a.activation = activation;
  a.output_dim = 4;
  return a;
}

// Checks every parameter and the observation gradient of the whole network against
// central differences of sum(R ⊙ net(x)).
void expect_network_gradients_match(const Architecture& architecture, std::uint64_t seed) {
  Rng rng(seed);
  NetworkT<double> net(architecture, rng, {1.0, 1.0});
  // Non-zero biases so their gradients and the ReLU masks are exercised.
  for (auto& p : net.parameters()) {
    if (p.shape.size() == 1) *p.value = test::random_matrix(p.value->rows(), 1, seed + 1, 0.3);
  }
  net.set_input_grad_enabled(true);
  Eigen::MatrixXd observation = test::random_matrix(architecture.observation_dim(), 3, seed + 2);
  const Eigen::MatrixXd projection = test::random_matrix(architecture.output_dim, 3, seed + 3);
  auto loss = [&] { return net.forward(observation).cwiseProduct(projection).sum(); };

  net.zero_grad();
  net.forward(observation);
  net.backward(projection);
  const Eigen::MatrixXd input_grad = net.input_grad();
  const auto input_check =
      check_gradient(loss, observation.data(), observation.size(), input_grad.data());
  EXPECT_TRUE(input_check.passed) << "observation gradient " << input_check.message;
  for (const auto& p : net.parameters()) {
    const TensorT<double> analytic = *p.grad;
    const auto check = check_gradient(loss, p.value->data(), p.value->size(), analytic.data());
    EXPECT_TRUE(check.passed) << p.name << " gradient " << check.message;
  }
}

TEST(Network, ImageAndScalarTanhNetworkGradientsMatchFiniteDifferences) {
  expect_network_gradients_match(image_and_scalars(Activation::tanh), 1);
}

TEST(Network, ImageAndScalarReluNetworkGradientsMatchFiniteDifferences) {
  expect_network_gradients_match(image_and_scalars(Activation::relu), 2);
}

TEST(Network, StridedImageOnlyNetworkGradientsMatchFiniteDifferences) {
  Architecture a = image_and_scalars(Activation::tanh);
  a.scalar_dim = 0;
  a.conv.stride = 2;
  expect_network_gradients_match(a, 3);
}

TEST(Network, ScalarOnlyMlpGradientsMatchFiniteDifferences) {
  Architecture a;
  a.scalar_dim = 5;
  a.hidden = {7, 6};
  a.output_dim = 2;
  expect_network_gradients_match(a, 4);
}

TEST(Network, NetworkWithoutHiddenLayersIsALinearHeadOnTheFeatures) {
  Architecture a = image_and_scalars(Activation::tanh);
  a.hidden = {};
  expect_network_gradients_match(a, 5);
}

TEST(Network, NamesParametersInOrderWithTorchShapes) {
  Architecture a = image_and_scalars(Activation::relu);
  Network net(a);
  std::vector<std::string> names;
  for (const auto& p : net.parameters()) names.push_back(p.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"conv.0.weight", "conv.0.bias", "conv.1.weight",
                                      "conv.1.bias", "mlp.0.weight", "mlp.0.bias", "mlp.1.weight",
                                      "mlp.1.bias", "head.weight", "head.bias"}));
  EXPECT_EQ(net.parameters()[2].shape, (std::vector<std::int64_t>{4, 3, 3, 3}));
  // 4 channels × 5 × 4 image features + 3 scalars feed the first hidden layer.
  EXPECT_EQ(net.parameters()[4].shape, (std::vector<std::int64_t>{6, 83}));
  EXPECT_EQ(net.parameters()[8].shape, (std::vector<std::int64_t>{4, 5}));
  EXPECT_EQ(net.parameter_count(), 3 * 18 + 3 + 4 * 27 + 4 + 6 * 83 + 6 + 5 * 6 + 5 + 4 * 5 + 4u);
}

TEST(Network, AppliesTheHiddenAndOutputGainsAndZeroesBiases) {
  Architecture a;
  a.scalar_dim = 16;
  a.hidden = {8};
  a.output_dim = 4;
  Rng rng(1);
  NetworkT<double> net(a, rng, {2.0, 0.5});
  const auto& p = net.parameters();
  // mlp.0.weight is 8 × 16 (wide): rows orthonormal times gain 2.
  EXPECT_TRUE(
      (*p[0].value * p[0].value->transpose()).isApprox(4.0 * Eigen::MatrixXd::Identity(8, 8)));
  EXPECT_TRUE(
      (*p[2].value * p[2].value->transpose()).isApprox(0.25 * Eigen::MatrixXd::Identity(4, 4)));
  EXPECT_TRUE(p[1].value->isZero());
  EXPECT_TRUE(p[3].value->isZero());
}

TEST(Network, SameSeedGivesTheSameWeightsAndOutputsByteForByte) {
  const Architecture a = image_and_scalars(Activation::relu);
  Rng ra(11), rb(11);
  Network first(a, ra), second(a, rb);
  for (std::size_t i = 0; i < first.parameters().size(); ++i) {
    const auto& x = *first.parameters()[i].value;
    const auto& y = *second.parameters()[i].value;
    ASSERT_EQ(std::memcmp(x.data(), y.data(), sizeof(float) * x.size()), 0);
  }
  const Matrix observation = test::random_matrix(a.observation_dim(), 5, 12).cast<float>();
  const Matrix out_first = first.forward(observation);
  const Matrix out_second = second.forward(observation);
  EXPECT_EQ(std::memcmp(out_first.data(), out_second.data(), sizeof(float) * out_first.size()), 0);
}

TEST(Network, FloatNetworkAgreesWithTheDoubleOne) {
  const Architecture a = image_and_scalars(Activation::tanh);
  Rng ra(3), rb(3);
  Network f(a, ra);
  NetworkT<double> d(a, rb);
  const Eigen::MatrixXd observation = test::random_matrix(a.observation_dim(), 4, 4);
  const Matrix out = f.forward(observation.cast<float>());
  EXPECT_TRUE(out.cast<double>().isApprox(d.forward(observation), 1e-5));
}

TEST(Network, BatchedForwardMatchesOneSampleAtATime) {
  const Architecture a = image_and_scalars(Activation::relu);
  Rng rng(5);
  NetworkT<double> net(a, rng);
  const Eigen::MatrixXd observation = test::random_matrix(a.observation_dim(), 6, 6);
  const Eigen::MatrixXd batched = net.forward(observation);
  for (Eigen::Index b = 0; b < 6; ++b) {
    EXPECT_TRUE(net.forward(observation.col(b)).isApprox(batched.col(b), 1e-12));
  }
}

TEST(Network, SeparateNetworksOnSeparateThreadsGiveTheSerialBytes) {
  const Architecture a = image_and_scalars(Activation::relu);
  const Matrix observation = test::random_matrix(a.observation_dim(), 8, 13).cast<float>();
  const Matrix grad_output = test::random_matrix(a.output_dim, 8, 14).cast<float>();
  struct Result {
    Matrix output;
    Tensor conv_weight_grad;
  };
  auto run = [&](Result* result) {
    Rng rng(21);
    Network net(a, rng);
    for (int i = 0; i < 20; ++i) {
      net.forward(observation);
      net.backward(grad_output);
    }
    result->output = net.forward(observation);
    result->conv_weight_grad = *net.parameters()[0].grad;
  };
  Result serial, first, second;
  run(&serial);
  std::thread t1(run, &first), t2(run, &second);
  t1.join();
  t2.join();
  for (const Result* r : {&first, &second}) {
    EXPECT_EQ(
        std::memcmp(r->output.data(), serial.output.data(), sizeof(float) * serial.output.size()),
        0);
    EXPECT_EQ(std::memcmp(r->conv_weight_grad.data(), serial.conv_weight_grad.data(),
                          sizeof(float) * serial.conv_weight_grad.size()),
              0);
  }
}

TEST(Network, CopyFromMakesTheTargetIdentical) {
  const Architecture a = image_and_scalars(Activation::relu);
  Rng ra(1), rb(2);
  Network online(a, ra), target(a, rb);
  target.copy_from(online);
  for (std::size_t i = 0; i < online.parameters().size(); ++i) {
    EXPECT_EQ(*target.parameters()[i].value, *online.parameters()[i].value);
  }
}

TEST(Network, PolyakUpdateMovesTheTargetByTau) {
  Architecture a;
  a.scalar_dim = 2;
  a.output_dim = 1;
  NetworkT<double> online(a), target(a);
  online.parameters()[0].value->setConstant(1.0);
  target.parameters()[0].value->setConstant(3.0);
  target.polyak_update(online, 0.25);
  EXPECT_DOUBLE_EQ((*target.parameters()[0].value)(0, 0), 0.25 * 1.0 + 0.75 * 3.0);
  EXPECT_THROW(target.polyak_update(online, 1.5), std::invalid_argument);
}

TEST(Network, RefusesToCopyFromADifferentArchitecture) {
  Architecture a;
  a.scalar_dim = 2;
  Architecture b = a;
  b.hidden = {3};
  Network x(a), y(b);
  EXPECT_THROW(x.copy_from(y), std::invalid_argument);
}

TEST(Network, RejectsObservationsOfTheWrongSize) {
  Network net(image_and_scalars(Activation::relu));
  EXPECT_THROW(net.forward(Matrix::Zero(5, 1)), std::invalid_argument);
}

TEST(Network, StaysUsableAfterBeingMoved) {
  Architecture a;
  a.scalar_dim = 2;
  a.hidden = {3};
  Rng rng(1);
  Network original(a, rng);
  const Matrix observation = Matrix::Ones(2, 1);
  const Matrix before = original.forward(observation);
  Network moved = std::move(original);
  EXPECT_EQ(moved.forward(observation), before);
  EXPECT_EQ(moved.parameters()[0].value->size(), 6);
}

}  // namespace
}  // namespace usv::nn
