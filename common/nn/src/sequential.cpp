#include "usv/nn/sequential.hpp"

#include <stdexcept>

#include "usv/nn/linear.hpp"
#include "usv/nn/reshape.hpp"

namespace usv::nn {

template <typename Scalar>
void SequentialT<Scalar>::add(std::unique_ptr<LayerT<Scalar>> layer, std::string name) {
  if (!layer) throw std::invalid_argument("Sequential::add: null layer");
  layers_.push_back(std::move(layer));
  names_.push_back(std::move(name));
}

template <typename Scalar>
auto SequentialT<Scalar>::forward(const Input& input) -> const Matrix& {
  if (layers_.empty()) {
    passthrough_ = input;
    return passthrough_;
  }
  const Matrix* x = &layers_.front()->forward(input);
  for (std::size_t i = 1; i < layers_.size(); ++i) x = &layers_[i]->forward(*x);
  return *x;
}

template <typename Scalar>
auto SequentialT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  if (layers_.empty()) {
    passthrough_ = grad_output;
    return passthrough_;
  }
  const Matrix* g = &layers_.back()->backward(grad_output);
  for (std::size_t i = layers_.size() - 1; i-- > 0;) g = &layers_[i]->backward(*g);
  return *g;
}

template <typename Scalar>
ParameterList<Scalar> SequentialT<Scalar>::parameters(const std::string& prefix) {
  ParameterList<Scalar> all;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    if (names_[i].empty()) continue;
    for (auto& p : layers_[i]->parameters(prefix + names_[i] + ".")) all.push_back(std::move(p));
  }
  return all;
}

template <typename Scalar>
Eigen::Index SequentialT<Scalar>::output_size(Eigen::Index input_size) const {
  for (const auto& layer : layers_) input_size = layer->output_size(input_size);
  return input_size;
}

template <typename Scalar>
SequentialT<Scalar> make_mlp(Eigen::Index input_dim, const std::vector<Eigen::Index>& hidden,
                             Eigen::Index output_dim, Activation activation) {
  SequentialT<Scalar> mlp;
  Eigen::Index width = input_dim;
  int index = 0;
  for (Eigen::Index next : hidden) {
    mlp.add(std::make_unique<LinearT<Scalar>>(width, next), std::to_string(index++));
    mlp.add(make_activation<Scalar>(activation));
    width = next;
  }
  if (output_dim > 0) {
    mlp.add(std::make_unique<LinearT<Scalar>>(width, output_dim), std::to_string(index));
  }
  return mlp;
}

ImageShape conv_encoder_output_shape(ImageShape input, const std::vector<Eigen::Index>& channels,
                                     Conv2dOptions options) {
  for (Eigen::Index out : channels) input = Conv2dT<float>(input, out, options).output_shape();
  return input;
}

template <typename Scalar>
SequentialT<Scalar> make_conv_encoder(ImageShape input, const std::vector<Eigen::Index>& channels,
                                      Conv2dOptions options, Activation activation) {
  SequentialT<Scalar> encoder;
  ImageShape shape = input;
  int index = 0;
  for (Eigen::Index out : channels) {
    auto conv = std::make_unique<Conv2dT<Scalar>>(shape, out, options);
    shape = conv->output_shape();
    encoder.add(std::move(conv), std::to_string(index++));
    encoder.add(make_activation<Scalar>(activation));
  }
  encoder.add(std::make_unique<FlattenT<Scalar>>(shape));
  return encoder;
}

template class SequentialT<float>;
template class SequentialT<double>;
template SequentialT<float> make_mlp<float>(Eigen::Index, const std::vector<Eigen::Index>&,
                                            Eigen::Index, Activation);
template SequentialT<double> make_mlp<double>(Eigen::Index, const std::vector<Eigen::Index>&,
                                              Eigen::Index, Activation);
template SequentialT<float> make_conv_encoder<float>(ImageShape, const std::vector<Eigen::Index>&,
                                                     Conv2dOptions, Activation);
template SequentialT<double> make_conv_encoder<double>(ImageShape, const std::vector<Eigen::Index>&,
                                                       Conv2dOptions, Activation);

}  // namespace usv::nn
