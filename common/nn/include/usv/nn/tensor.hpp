#pragma once

// Shared types of the neural-network library.
//
// Layout (see README.md): activations are column-major matrices with one column per
// sample, features down the rows. An image sample is stored as one column of C*H*W
// values in channel-major order: index c*H*W + y*W + x, the same order as a
// contiguous PyTorch C×H×W tensor, so "flatten" needs no data movement.
//
// Parameters are row-major so that their bytes are those of the PyTorch tensor of the
// same shape (linear weight [out, in], conv weight [out, in, kh, kw]); this is what the
// model file stores.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace usv::nn {

template <typename Scalar>
using MatrixT = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar>
using VectorT = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <typename Scalar>
using TensorT = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using Matrix = MatrixT<float>;
using Vector = VectorT<float>;
using Tensor = TensorT<float>;

// A view of one trainable tensor: what optimisers, clipping, target-network copies and
// the model file work on. The pointers refer into the owning layer, which keeps them
// stable for its lifetime (layers are heap-allocated and never reallocate parameters).
template <typename Scalar>
struct ParameterT {
  std::string name;                 // e.g. "conv.0.weight", "mlp.1.bias", "head.weight"
  std::vector<std::int64_t> shape;  // logical shape; value->size() is its product
  TensorT<Scalar>* value = nullptr;
  TensorT<Scalar>* grad = nullptr;
};

using Parameter = ParameterT<float>;

template <typename Scalar>
using ParameterList = std::vector<ParameterT<Scalar>>;

}  // namespace usv::nn
