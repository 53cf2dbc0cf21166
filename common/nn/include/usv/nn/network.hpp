#pragma once

#include <cmath>
#include <cstddef>

#include "usv/nn/architecture.hpp"
#include "usv/nn/init.hpp"
#include "usv/nn/linear.hpp"
#include "usv/nn/reshape.hpp"
#include "usv/nn/sequential.hpp"

namespace usv::nn {

struct InitOptions {
  // Orthogonal gain of every conv and hidden layer (CleanRL's layer_init default).
  double hidden_gain = std::sqrt(2.0);
  // Orthogonal gain of the head: CleanRL uses 0.01 for an actor's logits, 1 for a critic.
  double output_gain = 1.0;
};

// The network of an Architecture. Parameter names, in this order:
//   conv.<i>.weight [out, in, k, k], conv.<i>.bias [out]   (i = 0, 1, ...)
//   mlp.<j>.weight  [out, in],       mlp.<j>.bias  [out]   (j = 0, 1, ...)
//   head.weight     [output_dim, in], head.bias    [output_dim]
// Not copyable (optimisers hold pointers into it); use copy_from for target networks.
// One instance serves one thread at a time: forward caches activations for backward.
template <typename Scalar>
class NetworkT {
 public:
  using Matrix = MatrixT<Scalar>;
  using Input = Eigen::Ref<const Matrix>;

  // All parameters zero.
  explicit NetworkT(const Architecture& architecture);
  // Orthogonal weights, zero biases.
  NetworkT(const Architecture& architecture, Rng& rng, InitOptions init = {});

  NetworkT(const NetworkT&) = delete;
  NetworkT& operator=(const NetworkT&) = delete;
  NetworkT(NetworkT&&) noexcept = default;
  NetworkT& operator=(NetworkT&&) noexcept = default;

  // Re-draws every weight from rng in parameter order; biases become zero.
  void initialise(Rng& rng, InitOptions init = {});

  // observation: observation_dim() × batch (image first, then scalars).
  // Returns output_dim × batch.
  const Matrix& forward(const Input& observation);

  // dLoss/dOutput of the last forward(); accumulates into the parameter gradients.
  void backward(const Input& grad_output);

  // dLoss/dObservation of the last backward(). Only computed when enabled (it costs an
  // extra product through the first conv layer that training never needs).
  void set_input_grad_enabled(bool enabled);
  const Matrix& input_grad() const;

  const ParameterList<Scalar>& parameters() const { return parameters_; }
  std::size_t parameter_count() const;
  void zero_grad();

  // Hard target update: copies every parameter value. Throws std::invalid_argument if
  // the architectures differ.
  void copy_from(const NetworkT& other);
  // Soft target update: this = tau · other + (1 - tau) · this.
  void polyak_update(const NetworkT& other, double tau);

  const Architecture& architecture() const { return architecture_; }

 private:
  void check_same_architecture(const NetworkT& other, const char* operation) const;

  Architecture architecture_;
  SequentialT<Scalar> encoder_;  // conv stack + flatten; empty without an image
  ConcatT<Scalar> concat_;
  SequentialT<Scalar> mlp_;
  std::unique_ptr<LinearT<Scalar>> head_;
  ParameterList<Scalar> parameters_;
  std::size_t head_parameter_begin_ = 0;  // index of head.weight in parameters_
  bool input_grad_enabled_ = false;
  Matrix input_grad_;
};

using Network = NetworkT<float>;

}  // namespace usv::nn
