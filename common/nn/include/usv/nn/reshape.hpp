#pragma once

#include "usv/nn/conv2d.hpp"
#include "usv/nn/layer.hpp"

namespace usv::nn {

// C×H×W → C*H*W. Images are already stored flat in channel-major order (tensor.hpp),
// so this only checks the size and passes the data through; it exists so that a stack
// reads like the architecture it implements.
template <typename Scalar>
class FlattenT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  explicit FlattenT(ImageShape input_shape) : input_shape_(input_shape) {}

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  Eigen::Index output_size(Eigen::Index input_size) const override;

 private:
  ImageShape input_shape_;
  Matrix output_;
  Matrix grad_input_;
};

// Stacks image features on top of scalar features: [first; second] per column.
// Not a LayerT because it has two inputs.
template <typename Scalar>
class ConcatT {
 public:
  using Matrix = MatrixT<Scalar>;
  using Input = Eigen::Ref<const Matrix>;

  const Matrix& forward(const Input& first, const Input& second);
  // Splits dLoss/dOutput into the parts for each input.
  void backward(const Input& grad_output);
  const Matrix& grad_first() const { return grad_first_; }
  const Matrix& grad_second() const { return grad_second_; }

 private:
  Matrix output_;
  Matrix grad_first_;
  Matrix grad_second_;
};

using Flatten = FlattenT<float>;
using Concat = ConcatT<float>;

}  // namespace usv::nn
