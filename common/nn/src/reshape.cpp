#include "usv/nn/reshape.hpp"

#include <stdexcept>

namespace usv::nn {

template <typename Scalar>
auto FlattenT<Scalar>::forward(const Input& input) -> const Matrix& {
  output_size(input.rows());
  output_ = input;
  return output_;
}

template <typename Scalar>
auto FlattenT<Scalar>::backward(const Input& grad_output) -> const Matrix& {
  output_size(grad_output.rows());
  grad_input_ = grad_output;
  return grad_input_;
}

template <typename Scalar>
Eigen::Index FlattenT<Scalar>::output_size(Eigen::Index input_size) const {
  if (input_size != input_shape_.size()) {
    throw std::invalid_argument("Flatten: expected " + std::to_string(input_shape_.size()) +
                                " rows, got " + std::to_string(input_size));
  }
  return input_size;
}

template <typename Scalar>
auto ConcatT<Scalar>::forward(const Input& first, const Input& second) -> const Matrix& {
  if (first.cols() != second.cols()) {
    throw std::invalid_argument("Concat: batch sizes differ (" + std::to_string(first.cols()) +
                                " vs " + std::to_string(second.cols()) + ")");
  }
  output_.resize(first.rows() + second.rows(), first.cols());
  output_.topRows(first.rows()) = first;
  output_.bottomRows(second.rows()) = second;
  grad_first_.resize(first.rows(), first.cols());
  grad_second_.resize(second.rows(), second.cols());
  return output_;
}

template <typename Scalar>
void ConcatT<Scalar>::backward(const Input& grad_output) {
  if (grad_output.rows() != output_.rows() || grad_output.cols() != output_.cols()) {
    throw std::invalid_argument("Concat: output gradient does not match the last forward()");
  }
  grad_first_ = grad_output.topRows(grad_first_.rows());
  grad_second_ = grad_output.bottomRows(grad_second_.rows());
}

template class FlattenT<float>;
template class FlattenT<double>;
template class ConcatT<float>;
template class ConcatT<double>;

}  // namespace usv::nn
