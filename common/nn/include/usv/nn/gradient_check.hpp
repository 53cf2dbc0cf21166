#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace usv::nn {

struct GradientCheckOptions {
  double step = 1e-5;                // central-difference step h
  double relative_tolerance = 1e-6;  // of max(|analytic|, |numeric|)
  double absolute_tolerance = 1e-9;  // for entries whose gradient is ~0
};

struct GradientCheckResult {
  bool passed = true;
  // Largest |analytic - numeric| / (absolute + relative · max(|analytic|, |numeric|));
  // the check passes when it is <= 1.
  double worst_ratio = 0.0;
  Eigen::Index worst_index = -1;
  double worst_analytic = 0.0;
  double worst_numeric = 0.0;
  std::string message;  // names the worst entry, for test output
};

// Compares analytic[i] with (loss(x + h e_i) - loss(x - h e_i)) / 2h for each of the
// size entries of values, restoring every entry afterwards. Meant for double-precision
// instantiations of the layers: in double the difference quotient is accurate to ~1e-10,
// so a tolerance of 1e-6 is tight enough to catch any real mistake, whereas float
// checks need tolerances so loose that small errors pass.
GradientCheckResult check_gradient(const std::function<double()>& loss, double* values,
                                   Eigen::Index size, const double* analytic,
                                   const GradientCheckOptions& options = {});

}  // namespace usv::nn
