#include "usv/eval/evaluation.hpp"

#include "usv/planning/grid_search.hpp"
#include "usv/scenario/episode_source.hpp"

namespace usv::eval {

double optimal_length_m(const core::Grid& grid, const core::MotionRules& rules, core::Cell start,
                        core::Cell goal) {
  const auto found = planning::shortest_path(grid, rules, start, goal, 1.0);
  return found ? found->length_m : 0.0;
}

EpisodeRecord run_episode(core::Episode& env, planning::Planner& planner, core::StartGoal pair,
                          int index) {
  env.reset(pair.start, pair.goal);
  planner.begin_episode(pair.start, pair.goal);
  while (!env.done()) env.step(planner.next_action(env.observation()));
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
  return r;
}

EvalReport run_evaluation(std::shared_ptr<const core::Grid> chart, const std::string& chart_name,
                          const scenario::Scenario& scenario, planning::Planner& planner,
                          const EvaluationOptions& options) {
  const scenario::EpisodeSource source(*chart, scenario.episode, scenario.start_goal, options.seed);
  core::Episode env(chart, scenario.episode);
  planner.set_environment(chart, scenario.episode);
  EvalReport report;
  report.chart = chart_name;
  report.planner = planner.type();
  report.seed = options.seed;
  for (int i = 0; i < options.episodes; ++i) {
    report.episodes.push_back(run_episode(env, planner, source.episode(i), i));
    if (options.on_episode) options.on_episode(report.episodes.back());
  }
  return report;
}

}  // namespace usv::eval
