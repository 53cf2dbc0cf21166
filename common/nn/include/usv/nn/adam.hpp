#pragma once

#include <vector>

#include "usv/nn/tensor.hpp"

namespace usv::nn {

struct AdamOptions {
  double learning_rate = 3e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  // Added to sqrt(v_hat), not to v_hat inside the root (PyTorch's convention; the Adam
  // paper, Kingma & Ba 2015, Algorithm 1, writes the same). TensorFlow/Keras instead add
  // an "epsilon hat" to sqrt(v) before bias correction, which differs early in training.
  double eps = 1e-8;
};

// Adam (Kingma & Ba, "Adam: A Method for Stochastic Optimization", ICLR 2015), as
// torch.optim.Adam without weight decay or amsgrad. For step t = 1, 2, ...:
//   m = beta1 m + (1 - beta1) g
//   v = beta2 v + (1 - beta2) g²
//   p -= lr · (m / (1 - beta1^t)) / (sqrt(v / (1 - beta2^t)) + eps)
// The moments are float like the parameters; the bias corrections are computed in
// double. The optimiser keeps the parameter pointers it was given, so the network must
// outlive it.
template <typename Scalar>
class AdamT {
 public:
  AdamT(ParameterList<Scalar> parameters, AdamOptions options = {});

  // Applies one update from the current gradients (it does not zero them).
  void step();
  void zero_grad();

  // For learning-rate annealing.
  void set_learning_rate(double learning_rate) { options_.learning_rate = learning_rate; }
  const AdamOptions& options() const { return options_; }
  long long step_count() const { return step_count_; }
  const ParameterList<Scalar>& parameters() const { return parameters_; }

  // For checkpoints: the moments, row-major, in parameter order, and the step count.
  // restore() throws std::invalid_argument when the shapes do not fit.
  std::vector<std::vector<Scalar>> first_moments() const { return flatten(first_moment_); }
  std::vector<std::vector<Scalar>> second_moments() const { return flatten(second_moment_); }
  void restore(const std::vector<std::vector<Scalar>>& first,
               const std::vector<std::vector<Scalar>>& second, long long step_count);

 private:
  ParameterList<Scalar> parameters_;
  AdamOptions options_;
  std::vector<TensorT<Scalar>> first_moment_;
  std::vector<TensorT<Scalar>> second_moment_;
  long long step_count_ = 0;

  static std::vector<std::vector<Scalar>> flatten(const std::vector<TensorT<Scalar>>& tensors) {
    std::vector<std::vector<Scalar>> out;
    for (const auto& t : tensors) out.emplace_back(t.data(), t.data() + t.size());
    return out;
  }
};

using Adam = AdamT<float>;

}  // namespace usv::nn
