// Times the CNN actor of the paper's setting (radar image → two 16-channel 3×3 convs →
// MLP 64-64 → 8 logits) at batch 1 (acting) and batch 64 (a PPO minibatch). Prints
// microseconds per sample; asserts nothing.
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
  return 0;
}
