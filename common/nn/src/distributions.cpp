#include "usv/nn/distributions.hpp"

#include <stdexcept>
#include <string>

namespace usv::nn {

template <typename Scalar>
void CategoricalT<Scalar>::set_logits(const Eigen::Ref<const Matrix>& logits) {
  if (logits.rows() == 0) throw std::invalid_argument("Categorical: no actions");
  log_probs_.resize(logits.rows(), logits.cols());
  for (Eigen::Index b = 0; b < logits.cols(); ++b) {
    const Scalar shift = logits.col(b).maxCoeff();
    const Scalar log_sum = std::log((logits.col(b).array() - shift).exp().sum());
    log_probs_.col(b) = logits.col(b).array() - (shift + log_sum);
  }
  probs_ = log_probs_.array().exp();
}

template <typename Scalar>
void CategoricalT<Scalar>::check_actions(const std::vector<int>& actions) const {
  if (static_cast<Eigen::Index>(actions.size()) != batch_size()) {
    throw std::invalid_argument("Categorical: " + std::to_string(actions.size()) +
                                " actions for a batch of " + std::to_string(batch_size()));
  }
  for (int a : actions) {
    if (a < 0 || a >= num_actions()) {
      throw std::out_of_range("Categorical: action " + std::to_string(a) + " outside [0, " +
                              std::to_string(num_actions()) + ")");
    }
  }
}

template <typename Scalar>
auto CategoricalT<Scalar>::log_prob(const std::vector<int>& actions) const -> Vector {
  check_actions(actions);
  Vector out(batch_size());
  for (Eigen::Index b = 0; b < batch_size(); ++b) out(b) = log_probs_(actions[b], b);
  return out;
}

template <typename Scalar>
auto CategoricalT<Scalar>::entropy() const -> Vector {
  return -(probs_.array() * log_probs_.array()).colwise().sum().transpose();
}

template <typename Scalar>
auto CategoricalT<Scalar>::log_prob_grad(const std::vector<int>& actions,
                                         const Vector& weights) const -> Matrix {
  check_actions(actions);
  if (weights.size() != batch_size()) {
    throw std::invalid_argument("Categorical: weights size differs from the batch");
  }
  Matrix grad = -probs_ * weights.asDiagonal();
  for (Eigen::Index b = 0; b < batch_size(); ++b) grad(actions[b], b) += weights(b);
  return grad;
}

template <typename Scalar>
auto CategoricalT<Scalar>::entropy_grad(const Vector& weights) const -> Matrix {
  if (weights.size() != batch_size()) {
    throw std::invalid_argument("Categorical: weights size differs from the batch");
  }
  const Vector h = entropy();
  Matrix grad(num_actions(), batch_size());
  for (Eigen::Index b = 0; b < batch_size(); ++b) {
    grad.col(b) = -weights(b) * probs_.col(b).array() * (log_probs_.col(b).array() + h(b));
  }
  return grad;
}

template <typename Scalar>
std::vector<int> CategoricalT<Scalar>::sample(Rng& rng) const {
  std::vector<int> out(batch_size());
  for (Eigen::Index b = 0; b < batch_size(); ++b) {
    const double u = uniform01(rng);
    double cumulative = 0.0;
    int chosen = static_cast<int>(num_actions()) - 1;  // rounding can leave the sum < 1
    for (Eigen::Index a = 0; a < num_actions(); ++a) {
      cumulative += static_cast<double>(probs_(a, b));
      if (u < cumulative) {
        chosen = static_cast<int>(a);
        break;
      }
    }
    // Never return an action of probability zero through the rounding fallback.
    while (chosen > 0 && probs_(chosen, b) == Scalar(0)) --chosen;
    out[b] = chosen;
  }
  return out;
}

template <typename Scalar>
std::vector<int> CategoricalT<Scalar>::argmax() const {
  std::vector<int> out(batch_size());
  for (Eigen::Index b = 0; b < batch_size(); ++b) {
    Eigen::Index best = 0;
    for (Eigen::Index a = 1; a < num_actions(); ++a) {
      if (log_probs_(a, b) > log_probs_(best, b)) best = a;
    }
    out[b] = static_cast<int>(best);
  }
  return out;
}

template class CategoricalT<float>;
template class CategoricalT<double>;

}  // namespace usv::nn
