#pragma once

#include "usv/nn/layer.hpp"

namespace usv::nn {

// y = W x + b for every column x. W is [out, in], b is [out]; both start at zero
// (initialise them with init.hpp).
template <typename Scalar>
class LinearT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  LinearT(Eigen::Index in_features, Eigen::Index out_features);

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  ParameterList<Scalar> parameters(const std::string& prefix) override;
  Eigen::Index output_size(Eigen::Index input_size) const override;

  Eigen::Index in_features() const { return weight_.cols(); }
  Eigen::Index out_features() const { return weight_.rows(); }

  TensorT<Scalar>& weight() { return weight_; }
  TensorT<Scalar>& bias() { return bias_; }
  TensorT<Scalar>& weight_grad() { return weight_grad_; }
  TensorT<Scalar>& bias_grad() { return bias_grad_; }

 private:
  TensorT<Scalar> weight_;
  TensorT<Scalar> bias_;  // out × 1
  TensorT<Scalar> weight_grad_;
  TensorT<Scalar> bias_grad_;
  Matrix input_;
  Matrix output_;
  Matrix grad_input_;
};

using Linear = LinearT<float>;

}  // namespace usv::nn
