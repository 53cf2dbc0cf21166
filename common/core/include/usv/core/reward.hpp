#pragma once
// The paper's reward, r = r1 + r2 + r3 (docs: ../shared/docs/PAPER.md), with every
// constant a setting.
namespace usv::core {

struct RewardConfig {
  double closer = 5.0;             // r1 when the distance to the goal shrank
  double not_closer = -7.0;        // r1 otherwise
  double collision = -5.0;         // r2 on collision
  double idle = -0.002;            // r2 on every other step
  double goal = 100.0;             // r3 on reaching the goal
  double terminal_penalty = -5.0;  // r3 on collision or leaving the chart
  double goal_tolerance_cells = 0.1;  // "d_t <= 0.1": the goal is reached within this
};

enum class Outcome { kRunning, kGoal, kCollision, kOutOfBounds, kTimeout };

// "running", "goal", "collision", "out_of_bounds", "timeout".
const char* outcome_name(Outcome o);
bool is_terminal(Outcome o);

// Reward of one step. d_prev and d_now are distances to the goal in cells, before
// and after the move (after: of the cell the move aimed at, even if blocked).
// `event` is kRunning for an ordinary step, or the step's terminal outcome.
double step_reward(const RewardConfig& config, double d_prev, double d_now, Outcome event);

}  // namespace usv::core
