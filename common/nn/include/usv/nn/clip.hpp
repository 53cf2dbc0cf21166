#pragma once

#include "usv/nn/tensor.hpp"

namespace usv::nn {

// sqrt of the sum of squares of every gradient entry (accumulated in double).
template <typename Scalar>
double global_grad_norm(const ParameterList<Scalar>& parameters);

// torch.nn.utils.clip_grad_norm_: if the global norm exceeds max_norm, scale every
// gradient by max_norm / (norm + 1e-6). Returns the norm before clipping, which is worth
// logging.
template <typename Scalar>
double clip_grad_norm(const ParameterList<Scalar>& parameters, double max_norm);

}  // namespace usv::nn
