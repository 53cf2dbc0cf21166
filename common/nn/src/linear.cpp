#include "usv/nn/linear.hpp"

#include <stdexcept>

namespace usv::nn {

template <typename Scalar>
LinearT<Scalar>::LinearT(Eigen::Index in_features, Eigen::Index out_features) {
  if (in_features <= 0 || out_features <= 0) {
    throw std::invalid_argument(
        "Linear: feature counts must be positive, got in=" + std::to_string(in_features) +
        " out=" + std::to_string(out_features));
  }
  weight_.setZero(out_features, in_features);
  bias_.setZero(out_features, 1);
  weight_grad_.setZero(out_features, in_features);
  bias_grad_.setZero(out_features, 1);
}

template <typename Scalar>
auto LinearT<Scalar>::forward(const Input& input) -> const Matrix& {
  if (input.rows() != in_features()) {
    throw std::invalid_argument("Linear: expected " + std::to_string(in_features()) +
                                " input rows, got " + std::to_string(input.rows()));
  }
  input_ = input;
  output_.resize(out_features(), input.cols());
  output_.noalias() = weight_ * input_;
  output_.colwise() += bias_.col(0);
  return output_;
}

template <typename Scalar>
auto LinearT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  weight_grad_.noalias() += grad_output * input_.transpose();
  bias_grad_.col(0) += grad_output.rowwise().sum();
  grad_input_.resize(in_features(), grad_output.cols());
  grad_input_.noalias() = weight_.transpose() * grad_output;
  return grad_input_;
}

template <typename Scalar>
ParameterList<Scalar> LinearT<Scalar>::parameters(const std::string& prefix) {
  return {{prefix + "weight", {out_features(), in_features()}, &weight_, &weight_grad_},
          {prefix + "bias", {out_features()}, &bias_, &bias_grad_}};
}

template <typename Scalar>
Eigen::Index LinearT<Scalar>::output_size(Eigen::Index input_size) const {
  if (input_size != in_features()) {
    throw std::invalid_argument("Linear: expected input size " + std::to_string(in_features()) +
                                ", got " + std::to_string(input_size));
  }
  return out_features();
}

template class LinearT<float>;
template class LinearT<double>;

}  // namespace usv::nn
