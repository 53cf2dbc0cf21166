// Times the CNN actor of the paper's setting (radar image → two 16-channel 3×3 convs →
// MLP 64-64 → 8 logits) at batch 1 (acting) and batch 64 (a PPO minibatch). Prints
// microseconds per sample; asserts nothing. Then the generalists' actor (7 planes of
// 15 × 15, stride-2 convs of 16 and 32 channels, 5 scalars, MLP 64-64) at a PPO minibatch
// of 512, in multiply-adds per second, beside this build's ceiling: Eigen's own 1024³
// float product on one core, the same process.
//
// Usage: bench_nn [channels height width]   (default 1 11 11)

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "usv/nn/network.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Runs body repeatedly for at least min_seconds after a warm-up; returns seconds per call.
template <typename Body>
double time_per_call(Body&& body, double min_seconds = 0.5) {
  for (int i = 0; i < 20; ++i) body();
  long long calls = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    for (int i = 0; i < 50; ++i) body();
    calls += 50;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_seconds);
  return elapsed / static_cast<double>(calls);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace usv::nn;
  Architecture a;
  a.image = ImageShape{1, 11, 11};
  if (argc == 4) a.image = ImageShape{std::atol(argv[1]), std::atol(argv[2]), std::atol(argv[3])};
  a.conv_channels = {16, 16};
  a.scalar_dim = 3;
  a.hidden = {64, 64};
  a.activation = Activation::relu;
  a.output_dim = 8;
  Rng rng(1);
  Network net(a, rng, {std::sqrt(2.0), 0.01});
  std::printf("CNN actor %s, %zu parameters\n", to_json(a).dump().c_str(), net.parameter_count());
  std::printf("%6s %22s %30s\n", "batch", "forward us/sample", "forward+backward us/sample");
  for (Eigen::Index batch : {1, 64}) {
    Matrix observation = Matrix::Random(a.observation_dim(), batch);
    Matrix grad = Matrix::Random(a.output_dim, batch);
    volatile float sink = 0;
    const double forward = time_per_call([&] { sink = sink + net.forward(observation)(0, 0); });
    const double both = time_per_call([&] {
      net.forward(observation);
      net.backward(grad);
    });
    std::printf("%6ld %22.2f %30.2f\n", static_cast<long>(batch), 1e6 * forward / batch,
                1e6 * both / batch);
  }

  // The ceiling: a large square product, where Eigen's kernels run at their best.
  Matrix a_big = Matrix::Random(1024, 1024), b_big = Matrix::Random(1024, 1024), c_big(1024, 1024);
  const double gemm = time_per_call([&] { c_big.noalias() = a_big * b_big; }, 1.0);
  const double gemm_rate = 1024.0 * 1024.0 * 1024.0 / gemm;

  Architecture g;
  g.image = ImageShape{7, 15, 15};
  g.conv_channels = {16, 32};
  g.conv.stride = 2;
  g.scalar_dim = 5;
  g.hidden = {64, 64};
  g.activation = Activation::tanh;
  g.output_dim = 8;
  Network generalist(g, rng, {std::sqrt(2.0), 0.01});
  const Eigen::Index minibatch = 512;
  Matrix g_obs = Matrix::Random(g.observation_dim(), minibatch);
  Matrix g_grad = Matrix::Random(g.output_dim, minibatch);
  const double g_both = time_per_call([&] {
    generalist.forward(g_obs);
    generalist.backward(g_grad);
  }, 1.0);
  // Multiply-adds per sample: forward 64·63·16 + 16·144·32 + 517·64 + 64·64 + 64·8, backward
  // the first conv's weights only (its input gradient is skipped), the rest twice (weights
  // and input).
  const double forward_macs = 64.0 * 63 * 16 + 16.0 * 144 * 32 + 517.0 * 64 + 64.0 * 64 + 64.0 * 8;
  const double backward_macs = 64.0 * 63 * 16 + 2 * (forward_macs - 64.0 * 63 * 16);
  const double g_rate = minibatch * (forward_macs + backward_macs) / g_both;
  std::printf("\nbuild %s, one core\n", USV_SIMD_NAME);
  std::printf("Eigen 1024^3 float product        %8.1f G multiply-adds/s\n", gemm_rate * 1e-9);
  std::printf("generalists' actor, fwd+bwd at 512 %8.1f G multiply-adds/s (%.0f %% of the product, "
              "%.2f ms per minibatch)\n",
              g_rate * 1e-9, 100.0 * g_rate / gemm_rate, 1e3 * g_both);
  return 0;
}
