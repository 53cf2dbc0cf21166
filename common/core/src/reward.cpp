#include "usv/core/reward.hpp"

namespace usv::core {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kGoal: return "goal";
    case Outcome::kCollision: return "collision";
    case Outcome::kOutOfBounds: return "out_of_bounds";
    case Outcome::kTimeout: return "timeout";
  }
  return "unknown";
}

bool is_terminal(Outcome o) { return o != Outcome::kRunning; }

double step_reward(const RewardConfig& config, double d_prev, double d_now, Outcome event) {
  const double r1 = d_now < d_prev ? config.closer : config.not_closer;
  const double r2 = event == Outcome::kCollision ? config.collision : config.idle;
  double r3 = 0.0;
  if (event == Outcome::kGoal) r3 = config.goal;
  if (event == Outcome::kCollision || event == Outcome::kOutOfBounds) r3 = config.terminal_penalty;
  return r1 + r2 + r3;
}

}  // namespace usv::core
