#include "usv/nn/init.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

namespace usv::nn {

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double standard_normal(Rng& rng) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  const double u1 = 1.0 - uniform01(rng);  // (0, 1], so the log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
}

template <typename Scalar>
void orthogonal_init(TensorT<Scalar>& tensor, double gain, Rng& rng) {
  const Eigen::Index rows = tensor.rows();
  const Eigen::Index cols = tensor.size() / std::max<Eigen::Index>(rows, 1);
  if (rows == 0 || cols == 0) throw std::invalid_argument("orthogonal_init: empty tensor");
  const bool wide = rows < cols;
  const Eigen::Index tall_rows = wide ? cols : rows;
  const Eigen::Index tall_cols = wide ? rows : cols;
  // Fill in row-major order of the (rows × cols) view, as torch's normal_ does, so the
  // random stream maps to entries in the obvious order.
  Eigen::MatrixXd gaussian(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) gaussian(r, c) = standard_normal(rng);
  }
  Eigen::MatrixXd tall = wide ? Eigen::MatrixXd(gaussian.transpose()) : gaussian;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(tall);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall_rows, tall_cols);
  const Eigen::MatrixXd& r = qr.matrixQR();
  for (Eigen::Index j = 0; j < tall_cols; ++j) {
    if (r(j, j) < 0) q.col(j) = -q.col(j);
  }
  if (wide) q.transposeInPlace();
  q *= gain;
  // TensorT is row-major; write the rows × cols view entry by entry.
  Scalar* out = tensor.data();
  for (Eigen::Index rr = 0; rr < rows; ++rr) {
    for (Eigen::Index c = 0; c < cols; ++c) *out++ = static_cast<Scalar>(q(rr, c));
  }
}

template void orthogonal_init<float>(TensorT<float>&, double, Rng&);
template void orthogonal_init<double>(TensorT<double>&, double, Rng&);

}  // namespace usv::nn
