#include "usv/nn/gradient_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace usv::nn {

GradientCheckResult check_gradient(const std::function<double()>& loss, double* values,
                                   Eigen::Index size, const double* analytic,
                                   const GradientCheckOptions& options) {
  GradientCheckResult result;
  for (Eigen::Index i = 0; i < size; ++i) {
    const double saved = values[i];
    values[i] = saved + options.step;
    const double plus = loss();
    values[i] = saved - options.step;
    const double minus = loss();
    values[i] = saved;
    const double numeric = (plus - minus) / (2.0 * options.step);
    const double scale = std::max(std::abs(analytic[i]), std::abs(numeric));
    const double ratio = std::abs(analytic[i] - numeric) /
                         (options.absolute_tolerance + options.relative_tolerance * scale);
    if (!(ratio <= result.worst_ratio) || result.worst_index < 0) {
      result.worst_ratio = ratio;
      result.worst_index = i;
      result.worst_analytic = analytic[i];
      result.worst_numeric = numeric;
    }
  }
  result.passed = result.worst_index < 0 || result.worst_ratio <= 1.0;
  std::ostringstream message;
  message.precision(12);
  message << (result.passed ? "passed" : "FAILED") << ": worst entry " << result.worst_index
          << " analytic " << result.worst_analytic << " numeric " << result.worst_numeric
          << " (error/tolerance " << result.worst_ratio << ")";
  result.message = message.str();
  return result;
}

}  // namespace usv::nn
