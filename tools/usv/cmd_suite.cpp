// usv suite: planners x charts x knowledge modes on the same seeded pairs, into one
// Markdown and JSON table and a picture per chart and mode (layout: eval/suite.hpp).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/cli/args.hpp"
#include "usv/cli/progress.hpp"
#include "usv/core/radar.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/eval/suite.hpp"
#include "usv/pictures/chart_render.hpp"
#include "usv/planning/registry.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::tools {

int run_suite(const Args& argv) {
  cli::ArgParser args(
      "usv suite",
      "Runs every planner of a suite on every chart in every knowledge mode, on the "
      "same seeded pairs; writes results.md, results.json, per-run JSON and a PNG "
      "per chart and mode.");
  args.option("--config", "FILE.yaml", "the suite (config/suites/*.yaml)");
  args.option("--out", "DIR", "output folder", "runs/suite");
  args.option("--episodes", "N", "episodes per chart and mode (default: the suite's)");
  args.parse(argv);
  if (!args.has("--config"))
    args.fail("give --config FILE.yaml (for example config/suites/zero_shot.yaml)");
  auto suite = eval::load_suite_config(args.get("--config"));
  if (args.has("--episodes")) suite.episodes = args.get_int_in("--episodes", 1);
  const std::filesystem::path out = args.get("--out");
  // The error_code overload: a folder the file system refuses (a name over NAME_MAX, a path
  // through a file) would otherwise escape as filesystem_error, naming no option.
  std::error_code ec;
  std::filesystem::create_directories(out / "runs", ec);
  if (ec) {
    throw std::runtime_error("--out " + out.string() + ": cannot create the output folder (" +
                             ec.message() + ")");
  }

  // Load everything first, so a bad scenario or planner fails before any work.
  struct Chart {
    scenario::Scenario scenario;
    chart_io::Chart chart;
    std::shared_ptr<const core::Grid> grid;
  };
  std::vector<Chart> charts;
  for (const auto& path : suite.scenarios) {
    auto sc = scenario::load_scenario(path);
    auto loaded = chart_io::load_chart(sc.chart_path);
    if (const auto blind =
            scenario::check_radar_on_chart(sc, loaded.grid.resolution(), loaded.metadata.yaml_path);
        !blind.empty())
      std::cerr << "[WARN] " << sc.file << ": " << blind << "\n";
    if (const auto off =
            chart_io::resolution_warning(loaded.metadata.yaml_path, loaded.grid.width(),
                                         loaded.grid.height(), loaded.grid.resolution()))
      std::cerr << "[WARN] " << *off << "\n";
    auto grid = std::make_shared<const core::Grid>(scenario::burn_no_go_zones(
        loaded.grid, sc.no_go_zones, loaded.metadata.yaml_path, sc.file));
    charts.push_back({std::move(sc), std::move(loaded), std::move(grid)});
  }
  for (const auto& p : suite.planners) planning::make_planner(p.config.string(), std::nullopt);
  // The worlds too: a perturbation that does not fit one chart (too many rocks, no water
  // left) fails here, naming the suite, the mode and the scenario, not after hours of runs.
  std::vector<std::vector<knowledge::World>> worlds;  // [chart][knowledge mode]
  for (const auto& c : charts) {
    auto& of_chart = worlds.emplace_back();
    for (std::size_t i = 0; i < suite.knowledge.size(); ++i) {
      of_chart.push_back(knowledge::make_world(
          c.grid, suite.knowledge[i],
          suite.file + ": knowledge[" + std::to_string(i) + "] on " + c.scenario.file,
          c.chart.metadata.yaml_path));
    }
  }

  const int total =
      static_cast<int>(charts.size() * suite.knowledge.size() * suite.planners.size());
  cli::ProgressBar progress(total, "runs");
  int done = 0;
  std::vector<eval::SuiteRow> rows;
  for (std::size_t ci = 0; ci < charts.size(); ++ci) {
    const auto& c = charts[ci];
    for (std::size_t ki = 0; ki < suite.knowledge.size(); ++ki) {
      const auto& k = suite.knowledge[ki];
      const auto& world = worlds[ci][ki];
      const std::string mode = knowledge::to_string(k.mode);
      for (const auto& p : suite.planners) {
        auto planner = planning::make_planner(p.config.string(), std::nullopt);
        eval::EvaluationOptions options;
        options.episodes = suite.episodes;
        options.seed = suite.seed;
        const auto report =
            eval::run_evaluation(world, k.mode, c.chart.name, c.scenario, *planner, options);
        rows.push_back(eval::make_suite_row(p.name, report));
        // Every planner and mode of a chart runs the same pairs: one warning a chart.
        if (ki == 0 && &p == &suite.planners.front()) {
          const int step_limit = c.scenario.episode.step_limit;
          if (const int beyond = eval::episodes_beyond_step_limit(
                  report.episodes, c.grid->resolution(), step_limit)) {
            std::cerr << "[WARN] " << c.chart.name << ": " << beyond << " of "
                      << report.episodes.size()
                      << " pairs have their goal farther along the water than " << step_limit
                      << " moves can go (step_limit of " << c.scenario.file
                      << "): no planner can reach it; bound start_goal.max_separation_m or raise "
                         "step_limit\n";
          }
        }
        eval::write_json_file(out / "runs" / (c.chart.name + "_" + mode + "_" + p.name + ".json"),
                              eval::to_json(report));
        if (p.name == suite.picture) {
          std::vector<pictures::DrawnPath> paths;
          for (const auto& e : report.episodes)
            paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal,
                             std::to_string(e.index), core::outcome_name(e.outcome)});
          pictures::RenderOptions picture;
          picture.pixels_per_cell =
              pictures::fitting_pixels_per_cell(c.grid->width(), c.grid->height(), 4);
          picture.title = c.chart.name + " - " + p.name + " (" + mode + ")";
          picture.geo = chart_io::load_geo_bounds(c.chart.metadata.yaml_path, c.grid->width(),
                                                  c.grid->height());
          pictures::render_chart_png(*world.truth, paths,
                                     out / (c.chart.name + "_" + mode + ".png"), picture);
        }
        progress.update(++done);
      }
    }
  }
  progress.finish();
  const std::string md = eval::suite_markdown(rows, suite.baseline);
  {
    std::ofstream f(out / "results.md");
    f << "# Zero-shot suite: " << suite.file << "\n\n"
      << suite.episodes << " episodes per chart and mode, seed " << suite.seed << "; charts: ";
    for (std::size_t i = 0; i < charts.size(); ++i) f << (i ? ", " : "") << charts[i].chart.name;
    f << ".\n\n" << md;
  }
  eval::write_json_file(out / "results.json", eval::to_json(rows, suite.baseline));
  std::cout << md << "wrote " << (out / "results.md").string() << ", results.json, runs/*.json";
  if (!suite.picture.empty()) std::cout << " and a PNG per chart and mode";
  std::cout << "\n";
  return 0;
}

}  // namespace usv::tools
