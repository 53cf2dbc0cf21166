#pragma once
// A zero-shot suite: planners x charts x knowledge modes, each cell one in-process
// evaluation on the same seeded start/goal pairs, summarised into one table.
//
//   episodes: 100                      # per chart and mode (the same pairs for every planner)
//   seed: 1
//   scenarios:                         # one chart each (rules, radar, pair choice)
//     - ../scenarios/kornati_random.yaml
//   knowledge:                         # the modes; partial takes its perturbations here
//     - {mode: known}
//     - {mode: partial, seed: 7, phantom_land: 4, uncharted_rocks: 10}
//     - {mode: unknown}
//   planners:                          # name: planner config (relative to this file)
//     astar: ../planners/astar.yaml
//   picture: astar                     # whose paths each chart's picture shows (optional)
//   baseline: astar                    # every other planner compared pair by pair with it
//                                      # (optional; paired_comparison.hpp)
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "usv/eval/episode_record.hpp"
#include "usv/eval/paired_comparison.hpp"
#include "usv/knowledge/knowledge.hpp"

namespace usv::eval {

struct SuitePlanner {
  std::string name;
  std::filesystem::path config;
};

struct SuiteConfig {
  std::string file;
  int episodes = 100;
  std::uint64_t seed = 1;
  std::vector<std::filesystem::path> scenarios;
  std::vector<knowledge::KnowledgeConfig> knowledge;
  std::vector<SuitePlanner> planners;
  std::string picture;   // a planner's name, or empty
  std::string baseline;  // a planner's name, or empty
};

// Throws config::ConfigError naming file, key and value.
SuiteConfig load_suite_config(const std::filesystem::path& path);

// One cell of the suite.
struct SuiteRow {
  std::string chart;
  std::string knowledge;
  std::string planner;
  Summary summary;
  double decision_us_mean = 0.0;
  double decision_us_p99 = 0.0;
  double after_action_us_p99 = 0.0;  // Planner::after_action(), the work once a move is out
  std::vector<EpisodeResult> results;  // per episode, for paired comparisons
};

SuiteRow make_suite_row(const std::string& planner, const EvalReport& report);

// With a baseline, each other planner's row also holds "vs_baseline": its paired
// comparison with the baseline's row of the same chart and mode.
nlohmann::json to_json(const std::vector<SuiteRow>& rows, const std::string& baseline = "");
// Per knowledge mode: a table over all charts (episodes pooled) and a table of success
// per chart, planners in the suite's order; with a baseline, a table of every other
// planner against it, pair by pair over all charts.
std::string suite_markdown(const std::vector<SuiteRow>& rows, const std::string& baseline = "");

}  // namespace usv::eval
