#include "usv/nn/adam.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace usv::nn {

template <typename Scalar>
AdamT<Scalar>::AdamT(ParameterList<Scalar> parameters, AdamOptions options)
    : parameters_(std::move(parameters)), options_(options) {
  if (!(options.learning_rate >= 0) || !(options.beta1 >= 0 && options.beta1 < 1) ||
      !(options.beta2 >= 0 && options.beta2 < 1) || !(options.eps >= 0)) {
    throw std::invalid_argument("Adam: need lr >= 0, 0 <= beta1, beta2 < 1, eps >= 0");
  }
  for (const auto& p : parameters_) {
    if (!p.value || !p.grad)
      throw std::invalid_argument("Adam: parameter '" + p.name + "' is null");
    first_moment_.push_back(TensorT<Scalar>::Zero(p.value->rows(), p.value->cols()));
    second_moment_.push_back(TensorT<Scalar>::Zero(p.value->rows(), p.value->cols()));
  }
}

template <typename Scalar>
void AdamT<Scalar>::step() {
  ++step_count_;
  const double t = static_cast<double>(step_count_);
  const double correction1 = 1.0 - std::pow(options_.beta1, t);
  const double correction2 = 1.0 - std::pow(options_.beta2, t);
  const Scalar beta1 = static_cast<Scalar>(options_.beta1);
  const Scalar beta2 = static_cast<Scalar>(options_.beta2);
  // 1 - beta in double before rounding: 1 - 0.999f would be off by 1e-5 relative.
  const Scalar one_minus_beta1 = static_cast<Scalar>(1.0 - options_.beta1);
  const Scalar one_minus_beta2 = static_cast<Scalar>(1.0 - options_.beta2);
  const Scalar step_size = static_cast<Scalar>(options_.learning_rate / correction1);
  const Scalar root_correction2 = static_cast<Scalar>(std::sqrt(correction2));
  const Scalar eps = static_cast<Scalar>(options_.eps);
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    auto g = parameters_[i].grad->array();
    auto m = first_moment_[i].array();
    auto v = second_moment_[i].array();
    m = beta1 * m + one_minus_beta1 * g;
    v = beta2 * v + one_minus_beta2 * g.square();
    parameters_[i].value->array() -= step_size * m / (v.sqrt() / root_correction2 + eps);
  }
}

template <typename Scalar>
void AdamT<Scalar>::zero_grad() {
  for (auto& p : parameters_) p.grad->setZero();
}

template <typename Scalar>
void AdamT<Scalar>::restore(const std::vector<std::vector<Scalar>>& first,
                            const std::vector<std::vector<Scalar>>& second, long long step_count) {
  if (first.size() != parameters_.size() || second.size() != parameters_.size() || step_count < 0) {
    throw std::invalid_argument("Adam: a state for " + std::to_string(first.size()) +
                                " parameters, the optimiser has " +
                                std::to_string(parameters_.size()));
  }
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const auto n = static_cast<std::size_t>(first_moment_[i].size());
    if (first[i].size() != n || second[i].size() != n) {
      throw std::invalid_argument("Adam: the state of parameter '" + parameters_[i].name +
                                  "' has another size");
    }
    std::copy(first[i].begin(), first[i].end(), first_moment_[i].data());
    std::copy(second[i].begin(), second[i].end(), second_moment_[i].data());
  }
  step_count_ = step_count;
}

template class AdamT<float>;
template class AdamT<double>;

}  // namespace usv::nn
