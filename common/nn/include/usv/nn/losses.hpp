#pragma once

#include "usv/nn/tensor.hpp"

namespace usv::nn {

// Value / Q-function losses, averaged over every element (PyTorch's reduction="mean").
// Each returns the loss and, if grad is non-null, writes dLoss/dprediction into it.

// mean((prediction - target)^2)
template <typename Scalar>
Scalar mse_loss(const MatrixT<Scalar>& prediction, const MatrixT<Scalar>& target,
                MatrixT<Scalar>* grad = nullptr);

// mean(huber(prediction - target)) with huber(d) = d^2 / 2 for |d| <= delta, else
// delta (|d| - delta / 2): torch.nn.HuberLoss (equal to SmoothL1Loss for delta = 1).
template <typename Scalar>
Scalar huber_loss(const MatrixT<Scalar>& prediction, const MatrixT<Scalar>& target,
                  Scalar delta = Scalar(1), MatrixT<Scalar>* grad = nullptr);

}  // namespace usv::nn
