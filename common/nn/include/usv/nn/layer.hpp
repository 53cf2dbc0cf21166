#pragma once

#include <string>

#include "usv/nn/tensor.hpp"

namespace usv::nn {

// A layer maps a batch (one column per sample) to a batch. forward() caches what
// backward() needs, so a layer instance serves one caller at a time; give each thread
// its own network. Returned references point at buffers owned by the layer and stay
// valid until the next call, which lets a stack run without per-call allocations once
// the batch size is steady.
template <typename Scalar>
class LayerT {
 public:
  using Matrix = MatrixT<Scalar>;
  using Input = Eigen::Ref<const Matrix>;

  virtual ~LayerT() = default;

  virtual const Matrix& forward(const Input& input) = 0;

  // Takes dLoss/dOutput of the last forward(); adds dLoss/dParameter into the parameter
  // gradients (accumulating, as PyTorch does, so call zero_grad() between updates) and
  // returns dLoss/dInput.
  virtual const Matrix& backward(const Input& grad_output) = 0;

  // Parameters named "<prefix>weight", "<prefix>bias"; empty for parameter-free layers.
  virtual ParameterList<Scalar> parameters(const std::string& prefix) {
    (void)prefix;
    return {};
  }

  virtual Eigen::Index output_size(Eigen::Index input_size) const = 0;
};

}  // namespace usv::nn
