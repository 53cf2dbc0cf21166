#include "usv/scenario/scenario.hpp"

#include <functional>
#include <optional>

#include "usv/chart_io/chart_loader.hpp"
#include "usv/core/radar.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/knowledge/knowledge_config.hpp"

namespace usv::scenario {

namespace {

// A start or goal: a cell [x, y], or a position {lat: .., lon: ..} in degrees on a chart
// with a geo block, found on the chart by `to_cell` once the chart is known.
using ToCell = std::function<core::Cell(const config::ConfigNode& where, double lat, double lon)>;

core::Cell read_cell(const config::ConfigNode& node, const std::string& key, const ToCell& to_cell) {
  if (node.has(key) && node.yaml()[key].IsMap()) {
    const auto position = node.child(key);
    position.allow_only({"lat", "lon"});
    const double lat = position.required<double>("lat");
    const double lon = position.required<double>("lon");
    if (!(lat >= -90 && lat <= 90)) position.fail("lat", "a latitude must be in [-90, 90]");
    if (!(lon >= -180 && lon <= 360)) position.fail("lon", "a longitude must be in [-180, 360]");
    return to_cell(position, lat, lon);
  }
  if (node.has(key) && !node.yaml()[key].IsSequence()) {
    node.fail(key, "expected a cell [x, y] or a position {lat: .., lon: ..}, found " +
                       config::describe_value(node.yaml()[key]));
  }
  const auto v = node.required<std::vector<int>>(key);
  if (v.size() != 2) node.fail(key, "expected a cell [x, y], got " + std::to_string(v.size()) + " numbers");
  return {v[0], v[1]};
}

core::RadarConfig read_radar(const config::ConfigNode& node) {
  node.allow_only({"range_m", "off_chart_as_obstacle"});
  core::RadarConfig r;
  r.range_m = node.optional<double>("range_m", r.range_m);
  if (!(r.range_m >= 0.0)) node.fail("range_m", "must be a distance in metres >= 0, got " + std::to_string(r.range_m));
  r.off_chart_as_obstacle = node.optional<bool>("off_chart_as_obstacle", r.off_chart_as_obstacle);
  return r;
}

core::RewardConfig read_reward(const config::ConfigNode& node) {
  node.allow_only({"closer", "not_closer", "collision", "idle", "goal", "terminal_penalty",
                   "goal_tolerance_cells"});
  core::RewardConfig r;
  r.closer = node.optional<double>("closer", r.closer);
  r.not_closer = node.optional<double>("not_closer", r.not_closer);
  r.collision = node.optional<double>("collision", r.collision);
  r.idle = node.optional<double>("idle", r.idle);
  r.goal = node.optional<double>("goal", r.goal);
  r.terminal_penalty = node.optional<double>("terminal_penalty", r.terminal_penalty);
  r.goal_tolerance_cells = node.optional<double>("goal_tolerance_cells", r.goal_tolerance_cells);
  if (r.goal_tolerance_cells < 0.0 || r.goal_tolerance_cells >= 1.0) {
    node.fail("goal_tolerance_cells", "expected a number in [0, 1) (cells), got " +
                                          std::to_string(r.goal_tolerance_cells));
  }
  return r;
}

}  // namespace

std::vector<std::string> scenario_keys() {
  return {"chart", "charts", "episodes", "seed", "step_limit", "edge_policy", "allow_corner_cutting",
          "radar", "reward", "start_goal", "knowledge", "no_go_zones"};
}

core::EpisodeConfig read_episode_config(const config::ConfigNode& node) {
  core::EpisodeConfig e;
  e.step_limit = node.optional<int>("step_limit", e.step_limit);
  if (e.step_limit <= 0) node.fail("step_limit", "must be a positive number of steps, got " + std::to_string(e.step_limit));
  const auto edge = node.optional<std::string>("edge_policy", "terminate");
  if (edge == "terminate") e.edge_policy = core::EdgePolicy::kTerminate;
  else if (edge == "mask") e.edge_policy = core::EdgePolicy::kMask;
  else node.fail("edge_policy", "expected terminate or mask, got \"" + edge + "\"");
  e.motion.allow_corner_cutting = node.optional<bool>("allow_corner_cutting", false);
  if (auto radar = node.optional_child("radar")) e.radar = read_radar(*radar);
  if (auto reward = node.optional_child("reward")) e.reward = read_reward(*reward);
  return e;
}

StartGoalConfig read_start_goal(const config::ConfigNode& node, const ToCell& to_cell) {
  node.allow_only({"mode", "min_separation_m", "max_separation_m", "pairs", "max_attempts"});
  StartGoalConfig sg;
  const auto mode = node.optional<std::string>("mode", "random");
  if (mode == "random") sg.mode = StartGoalMode::kRandom;
  else if (mode == "fixed") sg.mode = StartGoalMode::kFixed;
  else node.fail("mode", "expected random or fixed, got \"" + mode + "\"");
  sg.sampling.min_separation_m = node.optional<double>("min_separation_m", sg.sampling.min_separation_m);
  sg.sampling.max_separation_m = node.optional<double>("max_separation_m", sg.sampling.max_separation_m);
  sg.sampling.max_attempts = node.optional<int>("max_attempts", sg.sampling.max_attempts);
  if (sg.sampling.min_separation_m < 0) node.fail("min_separation_m", "must be >= 0 metres");
  if (sg.sampling.max_separation_m < 0) node.fail("max_separation_m", "must be >= 0 metres (0: no bound)");
  if (sg.sampling.max_separation_m > 0 && sg.sampling.max_separation_m < sg.sampling.min_separation_m) {
    node.fail("max_separation_m", "must be 0 or at least min_separation_m");
  }
  if (sg.sampling.max_attempts <= 0) node.fail("max_attempts", "must be positive");
  if (sg.mode == StartGoalMode::kFixed) {
    for (const auto& pair : node.elements("pairs")) {
      pair.allow_only({"start", "goal"});
      sg.pairs.push_back({read_cell(pair, "start", to_cell), read_cell(pair, "goal", to_cell)});
    }
    if (sg.pairs.empty()) node.fail("pairs", "fixed mode needs at least one {start, goal} pair");
  } else if (node.has("pairs")) {
    node.fail("pairs", "pairs are only used with mode: fixed");
  }
  return sg;
}

Scenario read_scenario(const config::ConfigNode& node) {
  Scenario s;
  s.file = node.file();
  if (node.has("chart") == node.has("charts")) {
    node.fail(node.has("chart") ? "charts" : "chart",
              "give exactly one of chart (one map_server YAML) and charts (a list of them)");
  }
  if (node.has("chart")) {
    s.chart_paths.push_back(node.resolve_path(node.required<std::string>("chart")));
  } else {
    for (const auto& name : node.required<std::vector<std::string>>("charts")) {
      s.chart_paths.push_back(node.resolve_path(name));
    }
    if (s.chart_paths.empty()) node.fail("charts", "expected a non-empty list of chart YAML files");
  }
  s.chart_path = s.chart_paths.front();
  s.episodes = node.optional<int>("episodes", s.episodes);
  if (s.episodes <= 0) node.fail("episodes", "must be a positive number, got " + std::to_string(s.episodes));
  const auto seed = node.optional<long long>("seed", 1);
  if (seed < 0) node.fail("seed", "must be a non-negative integer, got " + std::to_string(seed));
  s.seed = static_cast<std::uint64_t>(seed);
  s.episode = read_episode_config(node);
  // Lat/lon starts and goals need the chart's geo reference: loaded once, on first use.
  std::optional<chart_io::Chart> chart;
  std::optional<geo::GeoReference> georef;
  const ToCell to_cell = [&](const config::ConfigNode& where, double lat, double lon) {
    if (s.chart_paths.size() > 1) where.fail("", "a position in lat/lon needs a scenario of one chart");
    if (!georef) {
      chart = chart_io::load_chart(s.chart_path);
      try {
        georef.emplace(geo::load_geo_reference(s.chart_path.string(), chart->grid));
      } catch (const geo::GeoError& e) {
        where.fail("", e.what());
      }
    }
    try {
      return georef->cell_at({lat, lon});
    } catch (const geo::GeoError& e) {
      where.fail("", e.what());
    }
  };
  if (auto sg = node.optional_child("start_goal")) s.start_goal = read_start_goal(*sg, to_cell);
  if (auto k = node.optional_child("knowledge")) s.knowledge = knowledge::read_knowledge_config(*k);
  if (node.has("no_go_zones")) {
    if (s.chart_paths.size() > 1) node.fail("no_go_zones", "no-go zones need a scenario of one chart");
    s.no_go_zones = read_no_go_zones(node);
    // Burnt once here, so a zone that does not fit the chart fails when the file is read.
    if (!chart) chart = chart_io::load_chart(s.chart_path);
    burn_no_go_zones(chart->grid, s.no_go_zones, s.chart_path.string(), s.file.empty() ? "scenario" : s.file);
  }
  return s;
}

std::string check_radar_on_chart(const Scenario& scenario, double resolution_m,
                                 const std::string& chart) {
  if (const auto problem = core::radar_window_problem(scenario.episode.radar, resolution_m);
      !problem.empty())
    throw config::ConfigError(scenario.file, "radar.range_m", problem + " (chart " + chart + ")");
  return core::radar_coverage_warning(scenario.episode.radar, resolution_m);
}

Scenario load_scenario(const std::filesystem::path& path) {
  const auto node = config::ConfigNode::load_file(path);
  if (!node.is_map()) node.fail("", "a scenario must be a mapping with at least a chart (or charts) key");
  node.allow_only(scenario_keys());
  return read_scenario(node);
}

}  // namespace usv::scenario
