#include "usv/nn/network.hpp"

#include <stdexcept>

namespace usv::nn {

template <typename Scalar>
NetworkT<Scalar>::NetworkT(const Architecture& architecture) : architecture_(architecture) {
  architecture_.validate();
  Eigen::Index features = architecture_.scalar_dim;
  if (architecture_.image) {
    encoder_ = make_conv_encoder<Scalar>(*architecture_.image, architecture_.conv_channels,
                                         architecture_.conv, architecture_.activation);
    features += encoder_.output_size(architecture_.image->size());
    if (!architecture_.conv_channels.empty()) {
      // Nothing upstream of the first conv learns, so skip its input gradient.
      static_cast<Conv2dT<Scalar>&>(encoder_.layer(0)).set_input_grad_enabled(false);
    }
  }
  mlp_ = make_mlp<Scalar>(features, architecture_.hidden, 0, architecture_.activation);
  const Eigen::Index head_in =
      architecture_.hidden.empty() ? features : architecture_.hidden.back();
  head_ = std::make_unique<LinearT<Scalar>>(head_in, architecture_.output_dim);

  parameters_ = encoder_.parameters("conv.");
  for (auto& p : mlp_.parameters("mlp.")) parameters_.push_back(std::move(p));
  head_parameter_begin_ = parameters_.size();
  for (auto& p : head_->parameters("head.")) parameters_.push_back(std::move(p));
}

template <typename Scalar>
NetworkT<Scalar>::NetworkT(const Architecture& architecture, Rng& rng, InitOptions init)
    : NetworkT(architecture) {
  initialise(rng, init);
}

template <typename Scalar>
void NetworkT<Scalar>::initialise(Rng& rng, InitOptions init) {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    auto& p = parameters_[i];
    if (p.shape.size() == 1) {
      p.value->setZero();
    } else {
      orthogonal_init(*p.value, i >= head_parameter_begin_ ? init.output_gain : init.hidden_gain,
                      rng);
    }
  }
}

template <typename Scalar>
auto NetworkT<Scalar>::forward(const Input& observation) -> const Matrix& {
  if (observation.rows() != architecture_.observation_dim()) {
    throw std::invalid_argument("Network: expected observations of " +
                                std::to_string(architecture_.observation_dim()) + " rows, got " +
                                std::to_string(observation.rows()));
  }
  const Eigen::Index image_rows = architecture_.image_size();
  const Eigen::Index scalar_rows = architecture_.scalar_dim;
  if (!architecture_.image) return head_->forward(mlp_.forward(observation));
  const Matrix& features = encoder_.forward(observation.topRows(image_rows));
  if (scalar_rows == 0) return head_->forward(mlp_.forward(features));
  return head_->forward(
      mlp_.forward(concat_.forward(features, observation.bottomRows(scalar_rows))));
}

template <typename Scalar>
void NetworkT<Scalar>::backward(const Input& grad_output) {
  const Matrix& grad_features = mlp_.backward(head_->backward(grad_output));
  if (!architecture_.image) {
    if (input_grad_enabled_) input_grad_ = grad_features;
    return;
  }
  const Eigen::Index image_rows = architecture_.image_size();
  const Eigen::Index scalar_rows = architecture_.scalar_dim;
  const Matrix* grad_image_features = &grad_features;
  if (scalar_rows > 0) {
    concat_.backward(grad_features);
    grad_image_features = &concat_.grad_first();
  }
  const Matrix& grad_image = encoder_.backward(*grad_image_features);
  if (input_grad_enabled_) {
    input_grad_.resize(architecture_.observation_dim(), grad_output.cols());
    input_grad_.topRows(image_rows) = grad_image;
    if (scalar_rows > 0) input_grad_.bottomRows(scalar_rows) = concat_.grad_second();
  }
}

template <typename Scalar>
void NetworkT<Scalar>::set_input_grad_enabled(bool enabled) {
  input_grad_enabled_ = enabled;
  if (architecture_.image && !architecture_.conv_channels.empty()) {
    static_cast<Conv2dT<Scalar>&>(encoder_.layer(0)).set_input_grad_enabled(enabled);
  }
}

template <typename Scalar>
auto NetworkT<Scalar>::input_grad() const -> const Matrix& {
  if (!input_grad_enabled_) {
    throw std::logic_error("Network::input_grad: call set_input_grad_enabled(true) first");
  }
  return input_grad_;
}

template <typename Scalar>
std::size_t NetworkT<Scalar>::parameter_count() const {
  std::size_t count = 0;
  for (const auto& p : parameters_) count += static_cast<std::size_t>(p.value->size());
  return count;
}

template <typename Scalar>
void NetworkT<Scalar>::zero_grad() {
  for (auto& p : parameters_) p.grad->setZero();
}

template <typename Scalar>
void NetworkT<Scalar>::check_same_architecture(const NetworkT& other, const char* operation) const {
  if (architecture_ != other.architecture_) {
    throw std::invalid_argument(std::string("Network::") + operation +
                                ": architectures differ: " + to_json(architecture_).dump() +
                                " vs " + to_json(other.architecture_).dump());
  }
}

template <typename Scalar>
void NetworkT<Scalar>::copy_from(const NetworkT& other) {
  check_same_architecture(other, "copy_from");
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    *parameters_[i].value = *other.parameters_[i].value;
  }
}

template <typename Scalar>
void NetworkT<Scalar>::polyak_update(const NetworkT& other, double tau) {
  check_same_architecture(other, "polyak_update");
  if (!(tau >= 0.0 && tau <= 1.0)) {
    throw std::invalid_argument("Network::polyak_update: tau must be in [0, 1], got " +
                                std::to_string(tau));
  }
  const Scalar t = static_cast<Scalar>(tau);
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    *parameters_[i].value =
        t * *other.parameters_[i].value + (Scalar(1) - t) * *parameters_[i].value;
  }
}

template class NetworkT<float>;
template class NetworkT<double>;

}  // namespace usv::nn
