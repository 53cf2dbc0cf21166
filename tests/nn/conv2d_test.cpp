#include "usv/nn/conv2d.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace usv::nn {
namespace {

// Direct nested-loop cross-correlation: the definition the im2col version must match.
Eigen::MatrixXd naive_conv(const Eigen::MatrixXd& input, ImageShape in, const TensorT<double>& w,
                           const TensorT<double>& b, Eigen::Index out_c, Conv2dOptions o) {
  const Eigen::Index out_h = (in.height + 2 * o.padding - o.kernel_size) / o.stride + 1;
  const Eigen::Index out_w = (in.width + 2 * o.padding - o.kernel_size) / o.stride + 1;
  const Eigen::Index k = o.kernel_size;
  Eigen::MatrixXd out(out_c * out_h * out_w, input.cols());
  for (Eigen::Index n = 0; n < input.cols(); ++n) {
    for (Eigen::Index oc = 0; oc < out_c; ++oc) {
      for (Eigen::Index y = 0; y < out_h; ++y) {
        for (Eigen::Index x = 0; x < out_w; ++x) {
          double sum = b(oc, 0);
          for (Eigen::Index c = 0; c < in.channels; ++c) {
            for (Eigen::Index ky = 0; ky < k; ++ky) {
              for (Eigen::Index kx = 0; kx < k; ++kx) {
                const Eigen::Index iy = y * o.stride + ky - o.padding;
                const Eigen::Index ix = x * o.stride + kx - o.padding;
                if (iy < 0 || iy >= in.height || ix < 0 || ix >= in.width) continue;
                // weight [oc, c, ky, kx] in row-major order
                sum += w(oc, (c * k + ky) * k + kx) *
                       input(c * in.height * in.width + iy * in.width + ix, n);
              }
            }
          }
          out(oc * out_h * out_w + y * out_w + x, n) = sum;
        }
      }
    }
  }
  return out;
}

struct ConvCase {
  const char* name;
  ImageShape input;
  Eigen::Index out_channels;
  Conv2dOptions options;
  ImageShape expected_output;
};

// Readable test names and failure messages instead of the struct's bytes.
void PrintTo(const ConvCase& c, std::ostream* os) { *os << c.name; }

class Conv2dCases : public ::testing::TestWithParam<ConvCase> {};

TEST_P(Conv2dCases, OutputShapeFollowsTheTorchFormula) {
  const ConvCase& c = GetParam();
  Conv2dT<double> conv(c.input, c.out_channels, c.options);
  EXPECT_EQ(conv.output_shape(), c.expected_output);
}

TEST_P(Conv2dCases, ForwardMatchesADirectNestedLoopConvolution) {
  const ConvCase& c = GetParam();
  Conv2dT<double> conv(c.input, c.out_channels, c.options);
  auto parameters = conv.parameters("");
  test::randomise_parameters(parameters, 3);
  const Eigen::MatrixXd input = test::random_matrix(c.input.size(), 3, 5);
  const Eigen::MatrixXd expected =
      naive_conv(input, c.input, conv.weight(), conv.bias(), c.out_channels, c.options);
  EXPECT_TRUE(conv.forward(input).isApprox(expected, 1e-12));
}

TEST_P(Conv2dCases, InputAndParameterGradientsMatchFiniteDifferences) {
  const ConvCase& c = GetParam();
  Conv2dT<double> conv(c.input, c.out_channels, c.options);
  auto parameters = conv.parameters("");
  test::randomise_parameters(parameters, 17);
  test::expect_layer_gradients_match(conv, test::random_matrix(c.input.size(), 2, 19), 23);
}

INSTANTIATE_TEST_SUITE_P(
    PaddingAndStride, Conv2dCases,
    ::testing::Values(ConvCase{"k3_s1_p1", {2, 5, 4}, 3, {3, 1, 1}, {3, 5, 4}},
                      ConvCase{"k3_s2_p1", {2, 5, 6}, 3, {3, 2, 1}, {3, 3, 3}},
                      ConvCase{"k3_s1_p0", {1, 4, 5}, 2, {3, 1, 0}, {2, 2, 3}},
                      ConvCase{"k2_s2_p0", {3, 4, 4}, 2, {2, 2, 0}, {2, 2, 2}},
                      ConvCase{"k5_s1_p2", {1, 3, 3}, 2, {5, 1, 2}, {2, 3, 3}},
                      ConvCase{"k1_s1_p0", {4, 3, 2}, 2, {1, 1, 0}, {2, 3, 2}}),
    [](const ::testing::TestParamInfo<ConvCase>& info) { return std::string(info.param.name); });

TEST(Conv2d, SumsAThreeByThreeNeighbourhoodWithZeroPadding) {
  // All-ones 3×3 kernel on a 1×3×3 image of 1..9: each output is the sum of the pixel's
  // in-bounds neighbours, e.g. the corner (0,0) sees 1+2+4+5 = 12.
  Conv2d conv({1, 3, 3}, 1);
  conv.weight().setOnes();
  Matrix image(9, 1);
  image << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  Matrix expected(9, 1);
  expected << 12, 21, 16, 27, 45, 33, 24, 39, 28;
  EXPECT_TRUE(conv.forward(image).isApprox(expected)) << conv.forward(image);
}

TEST(Conv2d, NamesItsWeightWithTheTorchShape) {
  Conv2d conv({3, 7, 7}, 16);
  const auto parameters = conv.parameters("conv.0.");
  EXPECT_EQ(parameters[0].name, "conv.0.weight");
  EXPECT_EQ(parameters[0].shape, (std::vector<std::int64_t>{16, 3, 3, 3}));
  EXPECT_EQ(parameters[1].name, "conv.0.bias");
  EXPECT_EQ(parameters[1].shape, (std::vector<std::int64_t>{16}));
}

TEST(Conv2d, WithoutInputGradientStillComputesTheSameParameterGradients) {
  Conv2dT<double> with({2, 4, 4}, 3), without({2, 4, 4}, 3);
  auto p_with = with.parameters("");
  auto p_without = without.parameters("");
  test::randomise_parameters(p_with, 4);
  test::randomise_parameters(p_without, 4);
  without.set_input_grad_enabled(false);
  const Eigen::MatrixXd input = test::random_matrix(32, 2, 5);
  const Eigen::MatrixXd grad = test::random_matrix(48, 2, 6);
  with.forward(input);
  with.backward(grad);
  without.forward(input);
  EXPECT_EQ(without.backward(grad).size(), 0);
  EXPECT_EQ(with.weight_grad(), without.weight_grad());
  EXPECT_EQ(with.bias_grad(), without.bias_grad());
}

TEST(Conv2d, RejectsAKernelLargerThanThePaddedImage) {
  EXPECT_THROW(Conv2d({1, 2, 2}, 1, {5, 1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace usv::nn
