#pragma once

#include <memory>
#include <string>

#include "usv/nn/layer.hpp"

namespace usv::nn {

enum class Activation { relu, tanh };

// "relu" / "tanh"; anything else throws std::invalid_argument naming the value.
Activation activation_from_string(const std::string& name);
std::string to_string(Activation activation);

// max(x, 0). The gradient at exactly 0 is taken as 0, like PyTorch.
template <typename Scalar>
class ReluT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  Eigen::Index output_size(Eigen::Index input_size) const override { return input_size; }

 private:
  Matrix output_;
  Matrix grad_input_;
};

template <typename Scalar>
class TanhT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  Eigen::Index output_size(Eigen::Index input_size) const override { return input_size; }

 private:
  Matrix output_;
  Matrix grad_input_;
};

template <typename Scalar>
std::unique_ptr<LayerT<Scalar>> make_activation(Activation activation);

using Relu = ReluT<float>;
using Tanh = TanhT<float>;

}  // namespace usv::nn
