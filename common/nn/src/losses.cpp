#include "usv/nn/losses.hpp"

#include <stdexcept>

namespace usv::nn {

namespace {

template <typename Scalar>
void check_same_shape(const MatrixT<Scalar>& prediction, const MatrixT<Scalar>& target) {
  if (prediction.rows() != target.rows() || prediction.cols() != target.cols() ||
      prediction.size() == 0) {
    throw std::invalid_argument("loss: prediction and target must have the same, non-empty shape");
  }
}

}  // namespace

template <typename Scalar>
Scalar mse_loss(const MatrixT<Scalar>& prediction, const MatrixT<Scalar>& target,
                MatrixT<Scalar>* grad) {
  check_same_shape(prediction, target);
  const Scalar n = static_cast<Scalar>(prediction.size());
  if (grad) *grad = (prediction - target) * (Scalar(2) / n);
  return (prediction - target).squaredNorm() / n;
}

template <typename Scalar>
Scalar huber_loss(const MatrixT<Scalar>& prediction, const MatrixT<Scalar>& target, Scalar delta,
                  MatrixT<Scalar>* grad) {
  check_same_shape(prediction, target);
  if (!(delta > Scalar(0))) throw std::invalid_argument("huber_loss: delta must be positive");
  const Scalar n = static_cast<Scalar>(prediction.size());
  using Array = Eigen::Array<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Array diff = (prediction - target).array();
  const Array abs_diff = diff.abs();
  const Scalar total =
      (abs_diff <= delta)
          .select(Scalar(0.5) * diff.square(), delta * (abs_diff - Scalar(0.5) * delta))
          .sum();
  if (grad) *grad = ((abs_diff <= delta).select(diff, delta * diff.sign()) / n).matrix();
  return total / n;
}

template float mse_loss<float>(const MatrixT<float>&, const MatrixT<float>&, MatrixT<float>*);
template double mse_loss<double>(const MatrixT<double>&, const MatrixT<double>&, MatrixT<double>*);
template float huber_loss<float>(const MatrixT<float>&, const MatrixT<float>&, float,
                                 MatrixT<float>*);
template double huber_loss<double>(const MatrixT<double>&, const MatrixT<double>&, double,
                                   MatrixT<double>*);

}  // namespace usv::nn
