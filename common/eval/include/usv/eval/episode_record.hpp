#pragma once
// One finished episode and a run's summary, in the one JSON layout that `usv eval`
// and the logger node both write, so their files compare cell for cell:
//
// {"chart": "zhoushan", "planner": "astar", "seed": 1,
//  "episodes": [{"index": 0, "start": [x, y], "goal": [x, y], "outcome": "goal",
//                "steps": 57, "path_length_m": 6124.3, "optimal_length_m": 6124.3,
//                "return": 212.9, "path": [[x, y], ...]}, ...],
//   (and, when the planner's begin_episode failed: "plan_status": {"code": "no_path",
//    "message": "no water route from (3, 4) to (9, 9) on the planner's 40x30 chart"};
//    and, from a logger of several vessels: "vessel": "/usv1")
//  "summary": {"episodes": 5, "success_rate": 1.0, "mean_path_length_ratio": 1.0,
//              "spl": 1.0, "collisions": 0, "out_of_bounds": 0, "timeouts": 0,
//              "mean_return": ...}}
//
// mean_path_length_ratio is over successful episodes: path_length_m / optimal_length_m.
// spl is success weighted by path length (Anderson et al., "On Evaluation of Embodied
// Navigation Agents", 2018), the mean over the episodes of success_length_weight(): one
// figure that a planner can raise neither by reaching less nor by longer paths.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "usv/core/grid.hpp"
#include "usv/core/reward.hpp"
#include "usv/planning/planner.hpp"

namespace usv::eval {

struct EpisodeRecord {
  int index = 0;
  core::Cell start;
  core::Cell goal;
  core::Outcome outcome = core::Outcome::kRunning;
  int steps = 0;
  double path_length_m = 0.0;
  double optimal_length_m = 0.0;  // A* on the known chart; 0 if unreachable
  double episode_return = 0.0;
  std::vector<core::Cell> path;
  planning::PlanStatus plan_status;  // what the planner's begin_episode said
  // The namespace of the simulator that ran it ("/usv1"), from a fleet's logger; "" for one
  // vessel, when JSON has no "vessel" key (the layout it always had).
  std::string vessel;
};

// An episode's term of SPL: optimal / max(path, optimal) when it reached the goal, else 0.
// Only defined for an episode with an optimum (optimal_length_m > 0).
double success_length_weight(const EpisodeRecord& e);

struct Summary {
  int episodes = 0;
  double success_rate = 0.0;
  double mean_path_length_ratio = 0.0;
  double spl = 0.0;  // over the episodes with an optimum (optimal_length_m > 0)
  // How many episodes each mean is over, so that means of several summaries pool exactly:
  // mean_path_length_ratio over the goals with an optimum, spl over the episodes with one.
  int ratio_episodes = 0;
  int spl_episodes = 0;
  int goals = 0;
  int collisions = 0;
  int out_of_bounds = 0;
  int timeouts = 0;
  double mean_return = 0.0;
  double mean_steps = 0.0;
};

struct EvalReport {
  std::string chart;
  std::string planner;
  std::uint64_t seed = 0;
  std::string knowledge = "known";  // what the planner's chart showed (knowledge::KnowledgeMode)
  std::vector<EpisodeRecord> episodes;
  // Wall time of next_action over every step of the run, microseconds (0: not measured).
  double decision_us_mean = 0.0;
  double decision_us_p99 = 0.0;
  // The same of Planner::after_action (the work done once a move is out), p99.
  double after_action_us_p99 = 0.0;
};

Summary summarise(const std::vector<EpisodeRecord>& episodes);

nlohmann::json to_json(const EpisodeRecord& record);
nlohmann::json to_json(const EvalReport& report);  // includes the summary
EpisodeRecord episode_from_json(const nlohmann::json& j);
// Write atomically (temp file, then rename): a reader never sees half a file.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& j);
void write_text_file(const std::filesystem::path& path, const std::string& text);

// A plain-text table, one row per episode, and a summary line.
std::string format_table_header();
std::string format_table_row(const EpisodeRecord& record);
std::string format_summary(const Summary& summary);

core::Outcome outcome_from_name(const std::string& name);

}  // namespace usv::eval
