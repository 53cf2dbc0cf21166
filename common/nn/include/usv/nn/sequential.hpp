#pragma once

#include <memory>
#include <string>
#include <vector>

#include "usv/nn/activations.hpp"
#include "usv/nn/conv2d.hpp"
#include "usv/nn/layer.hpp"

namespace usv::nn {

// Layers applied in order. Layers added with a name contribute parameters called
// "<prefix><name>.weight" etc.; unnamed ones (activations) have none.
template <typename Scalar>
class SequentialT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  SequentialT() = default;
  SequentialT(SequentialT&&) noexcept = default;
  SequentialT& operator=(SequentialT&&) noexcept = default;

  void add(std::unique_ptr<LayerT<Scalar>> layer, std::string name = {});

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  ParameterList<Scalar> parameters(const std::string& prefix) override;
  Eigen::Index output_size(Eigen::Index input_size) const override;

  bool empty() const { return layers_.empty(); }
  std::size_t size() const { return layers_.size(); }
  LayerT<Scalar>& layer(std::size_t index) { return *layers_.at(index); }

 private:
  std::vector<std::unique_ptr<LayerT<Scalar>>> layers_;
  std::vector<std::string> names_;
  Matrix passthrough_;  // what an empty stack returns
};

// Linear → activation for every entry of hidden, then (if output_dim > 0) a final
// Linear without activation. Linear layers are named "0", "1", ... so that with prefix
// "mlp." the parameters are "mlp.0.weight", "mlp.0.bias", "mlp.1.weight", ...
template <typename Scalar>
SequentialT<Scalar> make_mlp(Eigen::Index input_dim, const std::vector<Eigen::Index>& hidden,
                             Eigen::Index output_dim, Activation activation);

// Conv → activation for every entry of channels, then Flatten. Conv layers are named
// "0", "1", ...; the output size is channels.back() * H' * W'.
template <typename Scalar>
SequentialT<Scalar> make_conv_encoder(ImageShape input, const std::vector<Eigen::Index>& channels,
                                      Conv2dOptions options, Activation activation);

// The image that make_conv_encoder's last conv produces (the input if channels is empty).
ImageShape conv_encoder_output_shape(ImageShape input, const std::vector<Eigen::Index>& channels,
                                     Conv2dOptions options);

using Sequential = SequentialT<float>;

}  // namespace usv::nn
