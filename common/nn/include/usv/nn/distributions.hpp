#pragma once

#include <vector>

#include "usv/nn/init.hpp"
#include "usv/nn/tensor.hpp"

namespace usv::nn {

// A batch of categorical distributions given by unnormalised logits, one column per
// sample (actions × batch). Log-probabilities are computed with the log-sum-exp shift,
// so large logits do not overflow.
//
// Gradients are returned w.r.t. the logits for a weighted sum over the batch,
// d/dlogits Σ_b weight_b · f_b, so a caller forms e.g. the PPO surrogate by passing its
// per-sample coefficients as the weights.
template <typename Scalar>
class CategoricalT {
 public:
  using Matrix = MatrixT<Scalar>;
  using Vector = VectorT<Scalar>;

  CategoricalT() = default;
  explicit CategoricalT(const Eigen::Ref<const Matrix>& logits) { set_logits(logits); }

  // Recomputes the distribution; reuses the buffers when the shape is unchanged.
  void set_logits(const Eigen::Ref<const Matrix>& logits);

  Eigen::Index num_actions() const { return log_probs_.rows(); }
  Eigen::Index batch_size() const { return log_probs_.cols(); }
  const Matrix& probs() const { return probs_; }
  const Matrix& log_probs() const { return log_probs_; }

  // log p_b(actions[b]); throws std::out_of_range for an action outside [0, num_actions).
  Vector log_prob(const std::vector<int>& actions) const;
  // -Σ_a p log p per sample.
  Vector entropy() const;
  // d/dlogits Σ_b weights_b log p_b(a_b) = weights_b (onehot(a_b) - p_b).
  Matrix log_prob_grad(const std::vector<int>& actions, const Vector& weights) const;
  // d/dlogits Σ_b weights_b H_b = -weights_b p_b ⊙ (log p_b + H_b).
  Matrix entropy_grad(const Vector& weights) const;

  // One draw per sample by inverting the CDF with uniform01(rng), in sample order.
  std::vector<int> sample(Rng& rng) const;
  // Most probable action per sample; ties go to the lowest index.
  std::vector<int> argmax() const;

 private:
  void check_actions(const std::vector<int>& actions) const;

  Matrix log_probs_;
  Matrix probs_;
};

using Categorical = CategoricalT<float>;

}  // namespace usv::nn
