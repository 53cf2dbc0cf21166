#pragma once
#include <vector>

#include "usv/nn/layer.hpp"

namespace usv::nn {

// Channels × height × width of one image sample.
struct ImageShape {
  Eigen::Index channels = 0;
  Eigen::Index height = 0;
  Eigen::Index width = 0;

  Eigen::Index size() const { return channels * height * width; }
  bool operator==(const ImageShape& other) const {
    return channels == other.channels && height == other.height && width == other.width;
  }
};

struct Conv2dOptions {
  Eigen::Index kernel_size = 3;
  Eigen::Index stride = 1;
  Eigen::Index padding = 1;  // zero padding on every side
};

// 2-D cross-correlation (PyTorch's Conv2d) written as im2col + one matrix product per
// call, so Eigen's GEMM does the arithmetic for the whole batch at once. Input and
// output columns hold C×H×W images in channel-major order (tensor.hpp). Weight is
// [out, in, kh, kw], bias [out]; both start at zero.
template <typename Scalar>
class Conv2dT final : public LayerT<Scalar> {
 public:
  using typename LayerT<Scalar>::Matrix;
  using typename LayerT<Scalar>::Input;

  Conv2dT(ImageShape input_shape, Eigen::Index out_channels, Conv2dOptions options = {});

  const Matrix& forward(const Input& input) override;
  const Matrix& backward(const Input& grad_output) override;
  ParameterList<Scalar> parameters(const std::string& prefix) override;
  Eigen::Index output_size(Eigen::Index input_size) const override;

  // The first layer of a network never needs dLoss/dInput (nothing upstream learns), and
  // skipping it saves a GEMM and the col2im scatter. When disabled, backward() returns
  // an empty matrix.
  void set_input_grad_enabled(bool enabled) { input_grad_enabled_ = enabled; }

  const ImageShape& input_shape() const { return input_shape_; }
  const ImageShape& output_shape() const { return output_shape_; }

  TensorT<Scalar>& weight() { return weight_; }  // out × (in*kh*kw)
  TensorT<Scalar>& bias() { return bias_; }
  TensorT<Scalar>& weight_grad() { return weight_grad_; }
  TensorT<Scalar>& bias_grad() { return bias_grad_; }

 private:
  // taps_[k * out_pixels + pixel]: the input row (within one sample's column) that
  // column k = (channel, ky, kx) reads for that output pixel, or -1 in the padding.
  // A table instead of per-row bounds logic: for the small radar images here (3x3 to
  // 11x11) the rows are so short that the per-row copy calls cost more than the data.
  void build_taps();
  // Fills columns_ (row n = (sample, output pixel), column k = (channel, ky, kx)).
  void im2col(const Input& input);
  // Scatters grad_columns_ back onto the input pixels, summing overlaps.
  void col2im(Eigen::Index batch);

  ImageShape input_shape_;
  ImageShape output_shape_;
  Conv2dOptions options_;
  bool input_grad_enabled_ = true;
  TensorT<Scalar> weight_;
  TensorT<Scalar> bias_;
  TensorT<Scalar> weight_grad_;
  TensorT<Scalar> bias_grad_;
  std::vector<Eigen::Index> taps_;
  Matrix columns_;       // (batch*out_pixels) × (in*kh*kw)
  Matrix product_;       // (batch*out_pixels) × out, reused for the output gradient
  Matrix grad_columns_;  // same shape as columns_
  Matrix output_;
  Matrix grad_input_;
};

using Conv2d = Conv2dT<float>;

}  // namespace usv::nn
