#pragma once
// A scenario file says what episodes to run; the simulator node, `usv eval` and the
// trainers read the same format, so the same file and seed give the same episodes
// everywhere. Keys (all optional but `chart`):
//
//   chart: ../charts/zhoushan.yaml   # map_server YAML, relative to this file
//   charts: [a.yaml, b.yaml]         # or several (training only): episode j of training env
//                                    # i runs on chart (i + j) mod N; start_goal applies to each
//   episodes: 5                      # how many episodes a run has
//   seed: 1                          # seeds start/goal sampling (episode i: own stream)
//   step_limit: 400                  # an episode times out after this many steps
//   edge_policy: terminate           # terminate | mask (see core/episode.hpp)
//   allow_corner_cutting: false
//   radar: {range_m: 153, off_chart_as_obstacle: true}
//   reward: {closer: 5, not_closer: -7, collision: -5, idle: -0.002, goal: 100,
//            terminal_penalty: -5, goal_tolerance_cells: 0.1}
//   start_goal:
//     mode: random                   # random | fixed
//     min_separation_m: 1500         # random: straight-line distance bounds
//     max_separation_m: 0            # 0: no upper bound
//     pairs:                         # fixed: cycled through by episode index
//       - {start: [20, 10], goal: [150, 70]}
//       - {start: {lat: 29.85, lon: 122.15}, goal: [150, 70]}   # lat/lon: a geo chart's cell
//   no_go_zones:                     # polygons burnt in as land (see no_go_zones.hpp)
//     - {name: anchorage, polygon: [{lat: 29.85, lon: 122.15}, {lat: 29.86, lon: 122.16}, {lat: 29.84, lon: 122.17}]}
//   knowledge:                       # what the planners' chart shows (default: mode known)
//     mode: partial                  # known | partial | unknown
//     seed: 7                        # seeds the perturbations
//     uncharted_rocks: 10            # partial: perturbations, see usv/knowledge/knowledge.hpp
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usv/config/config_node.hpp"
#include "usv/core/episode.hpp"
#include "usv/core/sampling.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/scenario/no_go_zones.hpp"

namespace usv::scenario {

enum class StartGoalMode { kRandom, kFixed };

struct StartGoalConfig {
  StartGoalMode mode = StartGoalMode::kRandom;
  core::SamplingConfig sampling;
  std::vector<core::StartGoal> pairs;  // fixed mode
};

struct Scenario {
  std::string file;                  // where it was read from ("" if built in code)
  std::filesystem::path chart_path;  // the first (often the only) chart, resolved against the file's folder
  std::vector<std::filesystem::path> chart_paths;  // every chart, chart_path first
  core::EpisodeConfig episode;
  StartGoalConfig start_goal;
  int episodes = 5;
  std::uint64_t seed = 1;
  knowledge::KnowledgeConfig knowledge;  // true and believed charts (knowledge::make_world)
  std::vector<NoGoZone> no_go_zones;     // burn_no_go_zones() onto the chart before make_world
};

Scenario load_scenario(const std::filesystem::path& path);

// The scenario's radar on a chart of `resolution_m` cells (`chart` names it): throws
// config::ConfigError naming the scenario file, radar.range_m and the chart when its window
// is wider than core::kMaxRadarHalfCells; otherwise returns what
// core::radar_coverage_warning() says ("" when the radar sees every neighbour).
std::string check_radar_on_chart(const Scenario& scenario, double resolution_m,
                                 const std::string& chart);

// The blocks, for files that embed them (trainer configs, node configs).
core::EpisodeConfig read_episode_config(const config::ConfigNode& node);
StartGoalConfig read_start_goal(const config::ConfigNode& node);
// The top-level keys of a scenario file (read_scenario() reads them all).
std::vector<std::string> scenario_keys();
Scenario read_scenario(const config::ConfigNode& node);

}  // namespace usv::scenario
