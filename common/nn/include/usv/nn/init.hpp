#pragma once

#include <random>

#include "usv/nn/tensor.hpp"

namespace usv::nn {

// The library's one random engine. Its output sequence is fixed by the C++ standard, and
// the conversions below are written out here rather than taken from <random>'s
// distributions (whose algorithms differ between standard libraries), so a seed gives
// the same bytes on every platform.
using Rng = std::mt19937_64;

// Uniform in [0, 1) with 53 random bits.
double uniform01(Rng& rng);
// Standard normal by the Box–Muller transform (one draw per call; no cached pair, so the
// result depends only on the engine state).
double standard_normal(Rng& rng);

// torch.nn.init.orthogonal_: view the tensor as rows = shape[0], cols = size / rows,
// fill a Gaussian matrix, take Q of its Householder QR (of the transpose when
// rows < cols), fix signs so diag(R) > 0, scale by gain. Rows (or columns, whichever
// are fewer) come out orthonormal times gain. Computed in double, then rounded.
template <typename Scalar>
void orthogonal_init(TensorT<Scalar>& tensor, double gain, Rng& rng);

}  // namespace usv::nn
