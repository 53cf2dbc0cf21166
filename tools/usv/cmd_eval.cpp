// usv eval: runs a planner over a scenario's episodes in this process and writes
// the episodes and a summary as JSON (layout: common/eval/episode_record.hpp).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/cli/args.hpp"
#include "usv/cli/progress.hpp"
#include "usv/core/radar.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/pictures/chart_render.hpp"
#include "usv/pictures/episode_video.hpp"
#include "usv/planning/registry.hpp"
#include "usv/route_export/path_export.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::tools {

int run_eval(const Args& argv) {
  cli::ArgParser args("usv eval",
                      "Runs a planner over episodes in process and writes the results as JSON.");
  args.option("--scenario", "FILE.yaml", "scenario: chart, rules, start/goal choice",
              std::string(USV_SOURCE_DIR) + "/config/scenarios/zhoushan_random.yaml");
  args.option("--chart", "FILE.yaml", "chart, replacing the scenario's");
  args.option("--planner", "TYPE", "planner type (astar, dijkstra, greedy, ...)");
  args.option("--planner-config", "FILE.yaml", "planner config: plugin: TYPE plus parameters");
  args.option("--knowledge", "MODE",
              "known | partial | unknown: what the planner's chart shows, replacing the scenario's "
              "knowledge mode (partial takes the scenario's perturbations)");
  args.option("--episodes", "N", "episodes (default: the scenario's)");
  args.option("--seed", "S", "seed (default: the scenario's)");
  args.option("--json", "OUT.json", "where to write the episodes and summary");
  args.option("--png", "OUT.png", "also draw the chart with every path");
  args.option("--video", "OUT.mp4",
              "an episode video: per step the chart, the USV, its radar radius and the planner's "
              "route and belief map where it has them");
  args.option("--video-episodes", "N", "episodes in the video, from the first", "1");
  args.option("--video-fps", "F", "frames (steps) per second of the video", "10");
  args.option("--geojson", "OUT.geojson",
              "every path as a GeoJSON LineString in lat/lon (geo charts)");
  args.option("--gpx", "OUT.gpx", "every path as a GPX 1.1 route, as OpenCPN imports (geo charts)");
  args.flag("--quiet", "no table on stdout");
  args.parse(argv);
  if (!args.has("--planner") && !args.has("--planner-config"))
    args.fail("give --planner TYPE or --planner-config FILE");
  // A config file given as the type is the usual slip: say which option takes it.
  if (const auto type = args.get_optional("--planner");
      type && (std::filesystem::path(*type).extension() == ".yaml" ||
               std::filesystem::path(*type).extension() == ".yml"))
    args.fail(
        "--planner takes a planner type (astar, dijkstra, dstar_lite, greedy, policy); "
        "for the planner config " +
        *type + " use --planner-config " + *type);

  // The files to write, checked now: a folder named for one lost the whole run at its end.
  for (const char* out : {"--json", "--png", "--video", "--geojson", "--gpx"})
    args.get_output_file(out);
  auto scenario = scenario::load_scenario(args.get("--scenario"));
  if (auto chart = args.get_optional("--chart")) {
    scenario.chart_path = *chart;
  } else if (scenario.chart_paths.size() > 1) {
    args.fail("scenario " + scenario.file + " lists " +
              std::to_string(scenario.chart_paths.size()) +
              " charts (for training); usv eval runs one: choose it with --chart FILE.yaml");
  }
  const auto chart = chart_io::load_chart(scenario.chart_path);
  if (const auto blind = scenario::check_radar_on_chart(scenario, chart.grid.resolution(),
                                                        chart.metadata.yaml_path);
      !blind.empty())
    std::cerr << "[WARN] " << scenario.file << " with " << chart.metadata.yaml_path << ": " << blind
              << "\n";
  if (const auto off = chart_io::resolution_warning(chart.metadata.yaml_path, chart.grid.width(),
                                                    chart.grid.height(), chart.grid.resolution()))
    std::cerr << "[WARN] " << *off << "\n";
  // Before the run, so a chart without a geo block fails at once.
  std::optional<geo::GeoReference> georef;
  if (args.has("--geojson") || args.has("--gpx"))
    georef.emplace(geo::load_geo_reference(chart.metadata.yaml_path, chart.grid));
  if (auto mode = args.get_optional("--knowledge")) {
    try {
      scenario.knowledge.mode = knowledge::parse_knowledge_mode(*mode);
      // The scenario's perturbations belong to its outdated chart: no other mode has any.
      if (scenario.knowledge.mode != knowledge::KnowledgeMode::kPartial)
        scenario.knowledge.perturbations = {};
    } catch (const std::invalid_argument& e) {
      args.fail(std::string("--knowledge: ") + e.what());
    }
  }
  auto planner =
      planning::make_planner(args.get_optional("--planner-config"), args.get_optional("--planner"));

  eval::EvaluationOptions options;
  options.episodes = args.has("--episodes") ? args.get_int_in("--episodes", 1) : scenario.episodes;
  options.seed = args.has("--seed") ? static_cast<std::uint64_t>(args.get_int_at_least("--seed", 0))
                                    : scenario.seed;
  const bool quiet = args.flag_set("--quiet");
  cli::ProgressBar progress(options.episodes, "episodes");
  int done = 0;
  if (!quiet) std::cout << eval::format_table_header() << "\n";
  options.on_episode = [&](const eval::EpisodeRecord& r) {
    if (!quiet) std::cout << eval::format_table_row(r) << std::endl;
    if (!r.plan_status.ok())
      std::cerr << "[WARN] episode " << r.index << ": " << planning::to_string(r.plan_status)
                << "\n";
    if (quiet) progress.update(++done);
  };
  // The perturbations come from the scenario (the mode perhaps from --knowledge).
  const auto world = knowledge::make_world(
      std::make_shared<const core::Grid>(scenario::burn_no_go_zones(
          chart.grid, scenario.no_go_zones, chart.metadata.yaml_path, scenario.file)),
      scenario.knowledge, scenario.file, chart.metadata.yaml_path);
  std::unique_ptr<pictures::EpisodeVideo> video;
  if (auto out = args.get_optional("--video")) {
    options.step_episodes = args.get_int_in("--video-episodes", 1);
    const double fps = args.get_double("--video-fps");
    if (!(fps > 0 && fps <= 120))
      args.fail("--video-fps: " + args.get("--video-fps") + " is not in (0, 120]");
    options.on_step = [&, out = *out, fps](const eval::StepView& v) {
      const auto* belief = v.planner.belief_map();
      if (!video) {
        // The first frame decides the layout: a second panel only for a planner with a memory.
        pictures::VideoOptions vo;
        vo.fps = fps;
        vo.hold_frames = static_cast<int>(std::lround(fps));
        vo.radar_range_m = scenario.episode.radar.range_m;
        vo.belief_panel = belief != nullptr;
        vo.title = chart.name + " - " + planner->type();
        video = std::make_unique<pictures::EpisodeVideo>(*world.truth, out, vo);
      }
      pictures::EpisodeFrame f;
      f.episode = v.episode;
      f.step = v.env.steps();
      f.step_limit = v.env.config().step_limit;
      f.start = v.env.start();
      f.goal = v.env.goal();
      f.usv = v.env.position();
      f.trail = v.env.path();
      if (v.env.done()) f.outcome = core::outcome_name(v.env.outcome());
      f.belief = belief;
      f.route = v.planner.current_route();
      video->add(f);
    };
  }
  auto report =
      eval::run_evaluation(world, scenario.knowledge.mode, chart.name, scenario, *planner, options);
  if (quiet) progress.finish();
  if (video) {
    video->close();
    std::cout << "wrote " << args.get("--video") << " (" << video->frames() << " frames, "
              << video->width() << "x" << video->height() << ", " << video->codec() << ")\n";
  }
  const auto summary = eval::summarise(report.episodes);
  std::cout << eval::format_summary(summary) << "\n";
  const int step_limit = scenario.episode.step_limit;
  if (const int beyond =
          eval::episodes_beyond_step_limit(report.episodes, chart.grid.resolution(), step_limit)) {
    std::cerr
        << "[WARN] " << beyond << " of " << report.episodes.size()
        << " episodes had their goal farther along the water than " << step_limit
        << " moves can go (step_limit of " << scenario.file
        << "): no planner can reach it; bound start_goal.max_separation_m or raise step_limit\n";
  }
  if (auto out = args.get_optional("--json")) {
    eval::write_json_file(*out, eval::to_json(report));
    std::cout << "wrote " << *out << "\n";
  }
  if (auto out = args.get_optional("--geojson")) {
    route_export::write_geojson(report, *georef, *out);
    std::cout << "wrote " << *out << "\n";
  }
  if (auto out = args.get_optional("--gpx")) {
    route_export::write_gpx(report, *georef, *out);
    std::cout << "wrote " << *out << "\n";
  }
  if (auto png = args.get_optional("--png")) {
    std::vector<pictures::DrawnPath> paths;
    for (const auto& e : report.episodes) {
      paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal, std::to_string(e.index),
                       core::outcome_name(e.outcome)});
    }
    pictures::RenderOptions picture;
    picture.title = chart.name + " - " + report.planner + " (" + report.knowledge + ")";
    // Lat/lon ticks on a geo chart, as usv chart render draws them.
    picture.geo = chart_io::load_geo_bounds(chart.metadata.yaml_path, chart.grid.width(),
                                            chart.grid.height());
    pictures::render_chart_png(*world.truth, paths, *png, picture);
    std::cout << "wrote " << *png << "\n";
  }
  return 0;
}

}  // namespace usv::tools
