#include "usv/eval/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "usv/core/percentile.hpp"
#include "usv/planning/grid_search.hpp"
#include "usv/scenario/episode_source.hpp"

namespace usv::eval {

double optimal_length_m(const core::Grid& grid, const core::MotionRules& rules, core::Cell start,
                        core::Cell goal) {
  const auto found = planning::shortest_path(grid, rules, start, goal, 1.0);
  return found ? found->length_m : 0.0;
}

int episodes_beyond_step_limit(const std::vector<EpisodeRecord>& episodes, double resolution_m,
                               int step_limit) {
  const double reach_m = step_limit * std::sqrt(2.0) * resolution_m;
  return static_cast<int>(
      std::count_if(episodes.begin(), episodes.end(),
                    [&](const EpisodeRecord& e) { return e.optimal_length_m > reach_m; }));
}

EpisodeRecord run_episode(core::Episode& env, planning::Planner& planner, core::StartGoal pair,
                          int index, std::vector<double>* decision_us, const StepCallback& on_step,
                          std::vector<double>* after_action_us) {
  env.reset(pair.start, pair.goal);
  planning::PlanStatus plan_status = planner.begin_episode(pair.start, pair.goal);
  using Clock = std::chrono::steady_clock;
  while (!env.done()) {
    const auto t0 = Clock::now();
    const core::Action a = planner.next_action(env.observation());
    if (decision_us) {
      decision_us->push_back(
          std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    if (on_step) on_step(StepView{index, env, planner, a});
    // What the planner does once its move is out (Planner::after_action()), timed apart:
    // no decision waits for it when the scans come slower than it runs.
    const auto t1 = Clock::now();
    planner.after_action();
    if (after_action_us) {
      after_action_us->push_back(
          std::chrono::duration<double, std::micro>(Clock::now() - t1).count());
    }
    env.step(a);
  }
  if (on_step) on_step(StepView{index, env, planner, std::nullopt});
  EpisodeRecord r;
  r.index = index;
  r.start = pair.start;
  r.goal = pair.goal;
  r.outcome = env.outcome();
  r.steps = env.steps();
  r.path_length_m = env.path_length_m();
  r.optimal_length_m = optimal_length_m(env.grid(), env.config().motion, pair.start, pair.goal);
  r.episode_return = env.episode_return();
  r.path = env.path();
  r.plan_status = std::move(plan_status);
  return r;
}

EvalReport run_evaluation(std::shared_ptr<const core::Grid> chart, const std::string& chart_name,
                          const scenario::Scenario& scenario, planning::Planner& planner,
                          const EvaluationOptions& options) {
  return run_evaluation(knowledge::World{chart, chart}, knowledge::KnowledgeMode::kKnown,
                        chart_name, scenario, planner, options);
}

EvalReport run_evaluation(const knowledge::World& world, knowledge::KnowledgeMode mode,
                          const std::string& chart_name, const scenario::Scenario& scenario,
                          planning::Planner& planner, const EvaluationOptions& options) {
  const scenario::EpisodeSource source(*world.truth, scenario.episode, scenario.start_goal,
                                       options.seed);
  core::Episode env(world.truth, scenario.episode);
  planner.set_environment(world.believed, scenario.episode);
  EvalReport report;
  report.chart = chart_name;
  report.planner = planner.type();
  report.seed = options.seed;
  report.knowledge = knowledge::to_string(mode);
  std::vector<double> times, after_times;
  for (int i = 0; i < options.episodes; ++i) {
    report.episodes.push_back(
        run_episode(env, planner, source.episode(i), i, &times,
                    i < options.step_episodes ? options.on_step : StepCallback{}, &after_times));
    if (options.on_episode) options.on_episode(report.episodes.back());
  }
  if (!times.empty()) {
    double sum = 0.0;
    for (double t : times) sum += t;
    report.decision_us_mean = sum / static_cast<double>(times.size());
    report.decision_us_p99 = core::percentile(times, 0.99);
  }
  if (!after_times.empty()) report.after_action_us_p99 = core::percentile(after_times, 0.99);
  return report;
}

}  // namespace usv::eval
