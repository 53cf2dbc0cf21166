#pragma once
// Runs a planner over a scenario's episodes in this process: the same core and the
// same per-episode seeds as the simulator node, so the two agree cell for cell.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/eval/episode_record.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/planning/planner.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::eval {

// The A* length of the shortest water path, 0 when there is none.
double optimal_length_m(const core::Grid& grid, const core::MotionRules& rules, core::Cell start,
                        core::Cell goal);

// How many of `episodes` no planner could finish: the goal is farther along the water than
// `step_limit` moves can go, each at most a diagonal of a cell (e.g. a scenario of random
// pairs without max_separation_m given a chart far larger than its own).
int episodes_beyond_step_limit(const std::vector<EpisodeRecord>& episodes, double resolution_m,
                               int step_limit);

// One moment of an episode, for pictures: before each move, after the planner chose it
// (so its belief holds this step's scan), and once more when the episode has ended
// (`action` empty, env.done()).
struct StepView {
  int episode = 0;
  const core::Episode& env;
  const planning::Planner& planner;
  std::optional<core::Action> action;
};
using StepCallback = std::function<void(const StepView&)>;

// Runs one episode to its end. The planner has had set_environment() already. With
// `decision_us`, the wall time of each next_action call is appended to it; `on_step`
// (outside the timing) sees every step; with `after_action_us`, the wall time of each
// after_action call, made once on_step has seen the move.
EpisodeRecord run_episode(core::Episode& env, planning::Planner& planner, core::StartGoal pair,
                          int index, std::vector<double>* decision_us = nullptr,
                          const StepCallback& on_step = {},
                          std::vector<double>* after_action_us = nullptr);

struct EvaluationOptions {
  int episodes = 5;
  std::uint64_t seed = 1;
  std::function<void(const EpisodeRecord&)> on_episode;  // called after each episode
  // Called at every step of the first `step_episodes` episodes (the episode video).
  StepCallback on_step;
  int step_episodes = 0;
};

EvalReport run_evaluation(std::shared_ptr<const core::Grid> chart, const std::string& chart_name,
                          const scenario::Scenario& scenario, planning::Planner& planner,
                          const EvaluationOptions& options);

// The same on a world whose planner knows only the believed chart: start/goal pairs,
// the episodes and optimal_length_m are of the truth, the planner is given `believed`.
// The report's knowledge names `mode`.
EvalReport run_evaluation(const knowledge::World& world, knowledge::KnowledgeMode mode,
                          const std::string& chart_name, const scenario::Scenario& scenario,
                          planning::Planner& planner, const EvaluationOptions& options);

}  // namespace usv::eval
