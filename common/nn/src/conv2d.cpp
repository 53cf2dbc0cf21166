#include "usv/nn/conv2d.hpp"

#include <algorithm>
#include <stdexcept>

namespace usv::nn {

namespace {

std::string describe(const ImageShape& shape) {
  return std::to_string(shape.channels) + "x" + std::to_string(shape.height) + "x" +
         std::to_string(shape.width);
}

Eigen::Index output_extent(Eigen::Index in, const Conv2dOptions& options) {
  return (in + 2 * options.padding - options.kernel_size) / options.stride + 1;
}

}  // namespace

template <typename Scalar>
Conv2dT<Scalar>::Conv2dT(ImageShape input_shape, Eigen::Index out_channels, Conv2dOptions options)
    : input_shape_(input_shape), options_(options) {
  if (input_shape.channels <= 0 || input_shape.height <= 0 || input_shape.width <= 0 ||
      out_channels <= 0) {
    throw std::invalid_argument("Conv2d: input " + describe(input_shape) + " and " +
                                std::to_string(out_channels) +
                                " output channels must all be positive");
  }
  if (options.kernel_size <= 0 || options.stride <= 0 || options.padding < 0) {
    throw std::invalid_argument("Conv2d: kernel_size and stride must be positive, padding >= 0");
  }
  if (input_shape.height + 2 * options.padding < options.kernel_size ||
      input_shape.width + 2 * options.padding < options.kernel_size) {
    throw std::invalid_argument("Conv2d: kernel " + std::to_string(options.kernel_size) +
                                " is larger than the padded input " + describe(input_shape));
  }
  output_shape_ = {out_channels, output_extent(input_shape.height, options),
                   output_extent(input_shape.width, options)};
  const Eigen::Index patch = input_shape.channels * options.kernel_size * options.kernel_size;
  weight_.setZero(out_channels, patch);
  bias_.setZero(out_channels, 1);
  weight_grad_.setZero(out_channels, patch);
  bias_grad_.setZero(out_channels, 1);
  build_taps();
}

template <typename Scalar>
void Conv2dT<Scalar>::build_taps() {
  const Eigen::Index in_h = input_shape_.height, in_w = input_shape_.width;
  const Eigen::Index out_h = output_shape_.height, out_w = output_shape_.width;
  const Eigen::Index k = options_.kernel_size, s = options_.stride, p = options_.padding;
  const Eigen::Index pixels = out_h * out_w;
  taps_.assign(static_cast<std::size_t>(weight_.cols() * pixels), -1);
  for (Eigen::Index c = 0; c < input_shape_.channels; ++c) {
    for (Eigen::Index ky = 0; ky < k; ++ky) {
      for (Eigen::Index kx = 0; kx < k; ++kx) {
        Eigen::Index* tap = taps_.data() + ((c * k + ky) * k + kx) * pixels;
        for (Eigen::Index oy = 0; oy < out_h; ++oy) {
          for (Eigen::Index ox = 0; ox < out_w; ++ox) {
            const Eigen::Index iy = oy * s + ky - p, ix = ox * s + kx - p;
            if (iy >= 0 && iy < in_h && ix >= 0 && ix < in_w) {
              tap[oy * out_w + ox] = (c * in_h + iy) * in_w + ix;
            }
          }
        }
      }
    }
  }
}

template <typename Scalar>
void Conv2dT<Scalar>::im2col(const Input& input) {
  const Eigen::Index batch = input.cols();
  const Eigen::Index pixels = output_shape_.height * output_shape_.width;
  columns_.resize(batch * pixels, weight_.cols());
  for (Eigen::Index col = 0; col < weight_.cols(); ++col) {
    const Eigen::Index* tap = taps_.data() + col * pixels;
    Scalar* dst = columns_.col(col).data();
    for (Eigen::Index b = 0; b < batch; ++b, dst += pixels) {
      const Scalar* image = input.col(b).data();
      for (Eigen::Index i = 0; i < pixels; ++i) dst[i] = tap[i] >= 0 ? image[tap[i]] : Scalar(0);
    }
  }
}

template <typename Scalar>
void Conv2dT<Scalar>::col2im(Eigen::Index batch) {
  const Eigen::Index pixels = output_shape_.height * output_shape_.width;
  grad_input_.setZero(input_shape_.size(), batch);
  // Same summation order as a loop over (channel, ky, kx), sample, output pixel, so the
  // sums do not depend on how the taps are stored.
  for (Eigen::Index col = 0; col < weight_.cols(); ++col) {
    const Eigen::Index* tap = taps_.data() + col * pixels;
    const Scalar* src = grad_columns_.col(col).data();
    for (Eigen::Index b = 0; b < batch; ++b, src += pixels) {
      Scalar* image = grad_input_.col(b).data();
      for (Eigen::Index i = 0; i < pixels; ++i) {
        if (tap[i] >= 0) image[tap[i]] += src[i];
      }
    }
  }
}

template <typename Scalar>
auto Conv2dT<Scalar>::forward(const Input& input) -> const Matrix& {
  if (input.rows() != input_shape_.size()) {
    throw std::invalid_argument("Conv2d: expected " + std::to_string(input_shape_.size()) +
                                " input rows (" + describe(input_shape_) + "), got " +
                                std::to_string(input.rows()));
  }
  const Eigen::Index batch = input.cols();
  const Eigen::Index pixels = output_shape_.height * output_shape_.width;
  im2col(input);
  product_.resize(columns_.rows(), output_shape_.channels);
  product_.noalias() = columns_ * weight_.transpose();
  // product_ is pixel-major per channel; the output wants each sample's channels
  // stacked, so copy contiguous runs of one channel of one sample.
  output_.resize(output_shape_.size(), batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    for (Eigen::Index o = 0; o < output_shape_.channels; ++o) {
      output_.col(b).segment(o * pixels, pixels) =
          product_.col(o).segment(b * pixels, pixels).array() + bias_(o, 0);
    }
  }
  return output_;
}

template <typename Scalar>
auto Conv2dT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  const Eigen::Index batch = grad_output.cols();
  const Eigen::Index pixels = output_shape_.height * output_shape_.width;
  if (grad_output.rows() != output_shape_.size() || batch * pixels != columns_.rows()) {
    throw std::invalid_argument("Conv2d: output gradient does not match the last forward()");
  }
  for (Eigen::Index b = 0; b < batch; ++b) {
    for (Eigen::Index o = 0; o < output_shape_.channels; ++o) {
      product_.col(o).segment(b * pixels, pixels) = grad_output.col(b).segment(o * pixels, pixels);
    }
  }
  weight_grad_.noalias() += product_.transpose() * columns_;
  bias_grad_.col(0) += product_.colwise().sum().transpose();
  if (!input_grad_enabled_) {
    grad_input_.resize(0, 0);
    return grad_input_;
  }
  grad_columns_.resize(columns_.rows(), columns_.cols());
  grad_columns_.noalias() = product_ * weight_;
  col2im(batch);
  return grad_input_;
}

template <typename Scalar>
ParameterList<Scalar> Conv2dT<Scalar>::parameters(const std::string& prefix) {
  const Eigen::Index k = options_.kernel_size;
  return {{prefix + "weight",
           {output_shape_.channels, input_shape_.channels, k, k},
           &weight_,
           &weight_grad_},
          {prefix + "bias", {output_shape_.channels}, &bias_, &bias_grad_}};
}

template <typename Scalar>
Eigen::Index Conv2dT<Scalar>::output_size(Eigen::Index input_size) const {
  if (input_size != input_shape_.size()) {
    throw std::invalid_argument("Conv2d: expected input size " +
                                std::to_string(input_shape_.size()) + ", got " +
                                std::to_string(input_size));
  }
  return output_shape_.size();
}

template class Conv2dT<float>;
template class Conv2dT<double>;

}  // namespace usv::nn
