#include "usv/nn/clip.hpp"

#include <cmath>
#include <stdexcept>

namespace usv::nn {

template <typename Scalar>
double global_grad_norm(const ParameterList<Scalar>& parameters) {
  double sum = 0.0;
  for (const auto& p : parameters) sum += p.grad->template cast<double>().squaredNorm();
  return std::sqrt(sum);
}

template <typename Scalar>
double clip_grad_norm(const ParameterList<Scalar>& parameters, double max_norm) {
  if (!(max_norm > 0)) throw std::invalid_argument("clip_grad_norm: max_norm must be positive");
  const double norm = global_grad_norm(parameters);
  const double coefficient = max_norm / (norm + 1e-6);
  if (coefficient < 1.0) {
    for (const auto& p : parameters) *p.grad *= static_cast<Scalar>(coefficient);
  }
  return norm;
}

template double global_grad_norm<float>(const ParameterList<float>&);
template double global_grad_norm<double>(const ParameterList<double>&);
template double clip_grad_norm<float>(const ParameterList<float>&, double);
template double clip_grad_norm<double>(const ParameterList<double>&, double);

}  // namespace usv::nn
