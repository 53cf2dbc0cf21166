#include "usv/rl/ppo_math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace usv::rl {

void compute_gae(const std::vector<float>& rewards, const std::vector<float>& values,
                 const std::vector<float>& dones, const std::vector<float>& last_values,
                 int n_steps, int n_envs, double gamma, double lambda,
                 std::vector<float>& advantages, std::vector<float>& returns) {
  const auto size = static_cast<std::size_t>(n_steps) * static_cast<std::size_t>(n_envs);
  if (rewards.size() != size || values.size() != size || dones.size() != size ||
      last_values.size() != static_cast<std::size_t>(n_envs)) {
    throw std::invalid_argument("compute_gae: buffer sizes do not match n_steps x n_envs");
  }
  advantages.assign(size, 0.0f);
  returns.assign(size, 0.0f);
  for (int e = 0; e < n_envs; ++e) {
    double next_advantage = 0.0;
    double next_value = last_values[static_cast<std::size_t>(e)];
    for (int t = n_steps - 1; t >= 0; --t) {
      const auto i = static_cast<std::size_t>(t) * n_envs + e;
      const double not_done = 1.0 - dones[i];
      const double delta = rewards[i] + gamma * next_value * not_done - values[i];
      next_advantage = delta + gamma * lambda * not_done * next_advantage;
      advantages[i] = static_cast<float>(next_advantage);
      returns[i] = static_cast<float>(next_advantage + values[i]);
      next_value = values[i];
    }
  }
}

void normalize_advantages(std::vector<float>& advantages) {
  const std::size_t n = advantages.size();
  if (n == 0) return;
  double mean = 0.0;
  for (float a : advantages) mean += a;
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (float a : advantages) var += (a - mean) * (a - mean);
  const double std = n > 1 ? std::sqrt(var / static_cast<double>(n - 1)) : 0.0;
  const double denom = n > 1 ? std + 1e-8 : 1.0;
  for (float& a : advantages) a = static_cast<float>((a - mean) / denom);
}

ClippedLoss clipped_policy_loss(const nn::Vector& new_logp, const nn::Vector& old_logp,
                                const std::vector<float>& advantages, double clip_eps,
                                double normaliser) {
  const Eigen::Index n = new_logp.size();
  if (old_logp.size() != n || static_cast<Eigen::Index>(advantages.size()) != n) {
    throw std::invalid_argument("clipped_policy_loss: sizes differ");
  }
  ClippedLoss out;
  out.grad.resize(n);
  double loss = 0.0;
  for (Eigen::Index b = 0; b < n; ++b) {
    const double log_ratio = static_cast<double>(new_logp[b]) - old_logp[b];
    const double r = std::exp(log_ratio);
    const double a = advantages[static_cast<std::size_t>(b)];
    const double r_clipped = std::clamp(r, 1.0 - clip_eps, 1.0 + clip_eps);
    const double unclipped = -a * r;
    const double clipped = -a * r_clipped;
    loss += std::max(unclipped, clipped);
    // Only the unclipped branch depends on the ratio; d(-a r)/d logp = -a r.
    out.grad[b] = static_cast<float>(unclipped >= clipped ? -a * r / normaliser : 0.0);
    out.approx_kl_sum += (r - 1.0) - log_ratio;
    if (std::abs(r - 1.0) > clip_eps) ++out.clipped;
  }
  out.loss = loss / normaliser;
  return out;
}

double explained_variance(const std::vector<float>& values, const std::vector<float>& returns) {
  const std::size_t n = returns.size();
  if (n == 0 || values.size() != n) return std::numeric_limits<double>::quiet_NaN();
  auto variance = [n](auto f) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += f(i);
    mean /= static_cast<double>(n);
    double var = 0.0;
    for (std::size_t i = 0; i < n; ++i) var += (f(i) - mean) * (f(i) - mean);
    return var / static_cast<double>(n);
  };
  const double var_y = variance([&](std::size_t i) { return static_cast<double>(returns[i]); });
  if (var_y == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double var_diff =
      variance([&](std::size_t i) { return static_cast<double>(returns[i]) - values[i]; });
  return 1.0 - var_diff / var_y;
}

ImitationLoss oracle_set_loss(const nn::Matrix& probs, const std::vector<std::uint8_t>& moves,
                              double weight) {
  if (static_cast<Eigen::Index>(moves.size()) != probs.cols())
    throw std::invalid_argument("oracle_set_loss: sizes differ");
  ImitationLoss out;
  out.grad = nn::Matrix::Zero(probs.rows(), probs.cols());
  for (Eigen::Index b = 0; b < probs.cols(); ++b) {
    const unsigned set = moves[static_cast<std::size_t>(b)];
    if (set == 0) continue;
    double in_set = 0.0;
    Eigen::Index best = 0;
    for (Eigen::Index a = 0; a < probs.rows(); ++a) {
      if (set & (1u << a)) in_set += probs(a, b);
      if (probs(a, b) > probs(best, b)) best = a;
    }
    in_set = std::max(in_set, 1e-30);
    out.loss -= std::log(in_set);
    if (set & (1u << best)) ++out.argmax_in_set;
    for (Eigen::Index a = 0; a < probs.rows(); ++a) {
      const double p = probs(a, b);
      const double q = (set & (1u << a)) ? p / in_set : 0.0;
      out.grad(a, b) = static_cast<float>(weight * (p - q));
    }
  }
  return out;
}

}  // namespace usv::rl
