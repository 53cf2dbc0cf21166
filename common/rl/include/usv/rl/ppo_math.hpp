#pragma once
// The arithmetic of a PPO update, as free functions so that tests can check each one
// against hand-computed numbers: a slip such as `a - mean / std` for `(a - mean) / std`
// trains, only worse, and nothing but a hand-computed number catches it.
#include <cstdint>
#include <vector>

#include "usv/nn/tensor.hpp"

namespace usv::rl {

// Generalised advantage estimation (Schulman et al. 2016) over a rollout of n_steps x
// n_envs, stored step-major: index t * n_envs + e.
//   dones[t*n+e] = 1 when env e's episode ended with the step taken at t (the value of
//   the next state is then not bootstrapped); last_values = V(s_T) of each env.
//   delta_t = r_t + gamma V(s_{t+1}) (1 - done_t) - V(s_t)
//   A_t     = delta_t + gamma lambda (1 - done_t) A_{t+1},    returns = A + V.
void compute_gae(const std::vector<float>& rewards, const std::vector<float>& values,
                 const std::vector<float>& dones, const std::vector<float>& last_values,
                 int n_steps, int n_envs, double gamma, double lambda,
                 std::vector<float>& advantages, std::vector<float>& returns);

// (a - mean(a)) / (std(a) + 1e-8), std with Bessel's correction like torch.std.
// Fewer than two values: only centred.
void normalize_advantages(std::vector<float>& advantages);

// The clipped surrogate of PPO-Clip for a set of samples, to be minimised:
//   L = (1/normaliser) sum_b max(-A_b r_b, -A_b clip(r_b, 1 - eps, 1 + eps)),
//   r_b = exp(new_logp_b - old_logp_b).
// `normaliser` is the minibatch size (a thread may hold only part of the minibatch).
struct ClippedLoss {
  double loss = 0.0;         // L
  nn::Vector grad;           // dL / d new_logp_b
  double approx_kl_sum = 0;  // sum_b (r_b - 1) - log r_b  (Schulman's low-variance k3)
  int clipped = 0;           // samples with |r_b - 1| > eps
};
ClippedLoss clipped_policy_loss(const nn::Vector& new_logp, const nn::Vector& old_logp,
                                const std::vector<float>& advantages, double clip_eps,
                                double normaliser);

// Imitation of an oracle that may have several best moves (PpoConfig::imitation_coef):
//   L = -sum_b weight log P_b(S_b),  P_b(S_b) = sum_{a in S_b} p_b(a),
// S_b the set bits of moves[b]: any of the oracle's equal moves is right, so which one
// the policy takes is left to it (a single label, the lowest index, would teach an
// arbitrary order of equal moves). dL/dlogits_b = weight (p_b - q_b), q_b = p_b on S_b
// renormalised, 0 elsewhere. `probs` is actions x batch. A sample with no set bit adds
// nothing.
struct ImitationLoss {
  double loss = 0.0;      // sum_b -log P_b(S_b), unweighted
  nn::Matrix grad;        // dL / dlogits
  int argmax_in_set = 0;  // samples whose most probable move is one of the oracle's
};
ImitationLoss oracle_set_loss(const nn::Matrix& probs, const std::vector<std::uint8_t>& moves,
                              double weight);

// 1 - Var(returns - values) / Var(returns); NaN when Var(returns) is 0 (as CleanRL).
double explained_variance(const std::vector<float>& values, const std::vector<float>& returns);

}  // namespace usv::rl
