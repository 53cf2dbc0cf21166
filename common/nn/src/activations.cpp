#include "usv/nn/activations.hpp"

#include <stdexcept>

namespace usv::nn {

Activation activation_from_string(const std::string& name) {
  if (name == "relu") return Activation::relu;
  if (name == "tanh") return Activation::tanh;
  throw std::invalid_argument("unknown activation '" + name + "' (expected \"relu\" or \"tanh\")");
}

std::string to_string(Activation activation) {
  return activation == Activation::relu ? "relu" : "tanh";
}

template <typename Scalar>
auto ReluT<Scalar>::forward(const Input& input) -> const Matrix& {
  output_ = input.cwiseMax(Scalar(0));
  return output_;
}

template <typename Scalar>
auto ReluT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  // The output is positive exactly where the input was, so it doubles as the mask.
  grad_input_ = grad_output.array() * (output_.array() > Scalar(0)).template cast<Scalar>();
  return grad_input_;
}

template <typename Scalar>
auto TanhT<Scalar>::forward(const Input& input) -> const Matrix& {
  output_ = input.array().tanh();
  return output_;
}

template <typename Scalar>
auto TanhT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  grad_input_ = grad_output.array() * (Scalar(1) - output_.array().square());
  return grad_input_;
}

template <typename Scalar>
std::unique_ptr<LayerT<Scalar>> make_activation(Activation activation) {
  if (activation == Activation::relu) return std::make_unique<ReluT<Scalar>>();
  return std::make_unique<TanhT<Scalar>>();
}

template class ReluT<float>;
template class ReluT<double>;
template class TanhT<float>;
template class TanhT<double>;
template std::unique_ptr<LayerT<float>> make_activation<float>(Activation);
template std::unique_ptr<LayerT<double>> make_activation<double>(Activation);

}  // namespace usv::nn
