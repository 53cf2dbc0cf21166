// usv chart: charts of real coasts. `make` rasterises the GSHHG shoreline of any region
// onto a UTM grid; `import` does the same for any raster, vector or S-57 ENC cell GDAL
// reads; `info` prints a chart's size, water, connected water areas and, for a
// geo chart, its bounds and true cell size.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "usv/chart_import/chart_import.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_make/gshhg_chart.hpp"
#include "usv/cli/args.hpp"
#include "usv/cli/progress.hpp"
#include "usv/config/config_node.hpp"
#include "usv/core/belief_map.hpp"
#include "usv/core/radar.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/eval/episode_record.hpp"
#include "usv/graph/recorded_episodes.hpp"
#include "usv/pictures/chart_render.hpp"
#include "usv/pictures/episode_video.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::tools {

namespace {

int info(const Args& argv) {
  cli::ArgParser args("usv chart info",
                      "Prints a chart's size, water share, connected water areas and, for a chart "
                      "with a geo block, its bounds in lat/lon and how far its cells are from "
                      "their declared size.");
  args.positional("CHART.yaml", "a map_server chart YAML");
  args.flag("--json", "print JSON instead of text");
  args.parse(argv);
  const auto info = chart_io::describe_chart(args.get("CHART.yaml"));
  // Also on stderr, where a script that reads the JSON or a person piping the text sees it.
  if (info.resolution_warning)
    std::cerr << "usv chart info: warning: " << *info.resolution_warning << "\n";
  if (args.flag_set("--json")) {
    std::cout << chart_io::to_json(info).dump(2) << "\n";
  } else {
    std::cout << chart_io::format_chart_info(info);
  }
  return 0;
}

int make(const Args& argv) {
  cli::ArgParser args(
      "usv chart make",
      "Makes a chart of any coast from the GSHHG full-resolution shoreline (Debian gmt + "
      "gmt-gshhg-full), on the UTM grid of the region's centre with square cells.");
  args.option("--region", "W/E/S/N", "degrees, west and south negative (GMT's -R order); across the antimeridian 179.5/-179.5 or 179.5/180.5",
              std::nullopt, true);
  args.option("--cell", "M", "cell size in metres", std::nullopt, true);
  args.option("-o", "NAME.yaml", "the chart YAML to write (NAME.png goes beside it)", std::nullopt,
              true);
  args.option("--max-cells", "N", "largest grid side allowed", "4096");
  args.option("--jobs", "N",
              "GMT runs at once, 1 to 64, each about 60 MB (default: one a core); the chart is the "
              "same for any");
  args.option("--tile-pixels", "N",
              "GMT rasterises the shoreline in tiles of N x N pixels, 4 a cell side; the chart is "
              "the same for any",
              "1024");
  args.parse(argv);
  args.get_output_file("-o");  // before GMT's minutes of work
  const auto region = chart_make::parse_region(args.get("--region"));
  const double cell = args.get_double("--cell");
  const auto grid = chart_make::plan_utm_grid(region, cell, args.get_int_in("--max-cells", 2));
  chart_make::MaskOptions mask_options;
  mask_options.jobs = args.has("--jobs")
                          ? args.get_int_in("--jobs", 1, 64)
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  mask_options.tile_pixels = args.get_int_in("--tile-pixels", 16, 65536);
  std::optional<cli::ProgressBar> progress;  // only for a mask of more than one tile
  mask_options.on_tile = [&](int done, int total) {
    if (total < 2) return;
    if (!progress) progress.emplace(total, "tiles");
    done < total ? progress->update(done) : progress->finish();
  };
  // Ctrl-C or SIGTERM ends GMT's runs and removes their files (they were left in the
  // temporary folder, the whole mask of a large region among them, up to 1.2 GB).
  dds::block_shutdown_signals();
  std::atomic<bool> stop{false};
  const auto stop_on_signal = dds::on_shutdown([&stop] { stop = true; });
  mask_options.stop_requested = [&stop] { return stop.load(); };
  chart_make::LandMask mask;
  try {
    mask = chart_make::make_land_mask(region, grid, mask_options);
    if (stop) throw chart_make::ChartMakeInterrupted("interrupted");
  } catch (const chart_make::ChartMakeInterrupted&) {
    if (progress && progress->interactive()) std::fputs("\n", stderr);  // end the bar's line
    std::cerr << "usv chart make: interrupted; " << args.get("-o") << " not written\n";
    return 130;
  }
  std::string command = "usv chart make --region " + args.get("--region") + " --cell " +
                        args.get("--cell") + " -o " +
                        std::filesystem::path(args.get("-o")).filename().string();
  chart_make::write_chart(mask, args.get("-o"), command);
  std::cout << "wrote " << args.get("-o") << ": " << grid.width << " x " << grid.height
            << " cells of " << cell << " m, UTM zone " << grid.zone << (grid.north ? "N" : "S")
            << " (EPSG:" << grid.epsg << "), " << static_cast<int>(100.0 * mask.land_share() + 0.5)
            << " % land\n";
  return 0;
}

int import(const Args& argv) {
  cli::ArgParser args(
      "usv chart import",
      "Makes a chart from a raster (GeoTIFF, netCDF mask: land where the value is above "
      "--threshold), a vector file (GeoJSON, Shapefile, GeoPackage: polygons are land) or an "
      "S-57 ENC cell (.000, updates .001+ applied: LNDARE land; OBSTRN, WRECKS, UWTROC hazards; "
      "with --draft, DEPARE/DRGARE and soundings shallower than draft + safety depth; outside "
      "M_COVR unknown), through GDAL, on the UTM grid of the box's centre with square cells.");
  args.positional("SRC", "the file to import");
  args.option("-o", "NAME.yaml", "the chart YAML to write (NAME.png goes beside it)", std::nullopt,
              true);
  args.option("--cell", "M",
              "cell size in metres (default: the raster's pixel, else 1/500 of the longer side)");
  args.option("--bbox", "W,S,E,N", "degrees, the part to import (default: all of the data)");
  args.option("--layer", "NAME",
              "vector: the one layer whose polygons are land (default: every layer)");
  args.option("--threshold", "V", "raster: land where the value is above V", "0");
  args.option("--draft", "M",
              "S-57: the vessel's draft; depth areas and soundings shallower than "
              "draft + safety depth are obstacles");
  args.option("--safety-depth", "M", "S-57: water kept under the keel", "0");
  args.option("--max-cells", "N", "largest grid side allowed", "4096");
  args.parse(argv);
  args.get_output_file("-o");  // before GDAL's work
  chart_import::ImportOptions o;
  o.source = args.get("SRC");
  if (args.has("--cell")) o.cell_m = args.get_double("--cell");
  if (const auto bbox = args.get_optional("--bbox")) o.bbox = chart_import::parse_bbox(*bbox);
  o.layer = args.get_optional("--layer").value_or("");
  o.raster_threshold = args.get_double("--threshold");
  if (args.has("--draft")) o.draft_m = args.get_double("--draft");
  o.safety_depth_m = args.get_double("--safety-depth");
  if (args.has("--safety-depth") && args.get("--safety-depth") != "0" && !o.draft_m) {
    args.fail("--safety-depth needs --draft");
  }
  o.max_cells_per_side = args.get_int_in("--max-cells", 2);
  chart_import::ImportSummary summary;
  const auto mask = chart_import::import_chart(o, &summary);
  std::string command = "usv chart import " + o.source.filename().string();
  for (const char* key :
       {"--cell", "--bbox", "--layer", "--threshold", "--draft", "--safety-depth"}) {
    if (const auto v = args.get_optional(key); v && *v != "0")
      command += std::string(" ") + key + " " + *v;
  }
  command += " -o " + std::filesystem::path(args.get("-o")).filename().string();
  chart_make::write_chart(mask, args.get("-o"), command,
                          o.source.filename().string() + " (GDAL/OGR)");
  const auto& g = mask.grid;
  std::cout << "wrote " << args.get("-o") << ": " << g.width << " x " << g.height << " cells of "
            << g.cell_m << " m, UTM zone " << g.zone << (g.north ? "N" : "S") << " (EPSG:" << g.epsg
            << "), " << static_cast<int>(100.0 * mask.land_share() + 0.5) << " % obstacle\n";
  if (summary.kind == chart_import::SourceKind::kVector) {
    std::cout << "  " << summary.land_features << " land polygons\n";
  } else if (summary.kind == chart_import::SourceKind::kS57) {
    std::cout << "  S-57: " << summary.land_features << " LNDARE, " << summary.depth_areas
              << " depth areas (" << summary.shallow_depth_areas << " too shallow), "
              << summary.soundings << " soundings (" << summary.shallow_soundings
              << " too shallow), " << summary.hazards << " hazards, " << summary.coverage_areas
              << " coverage areas, " << summary.updates_applied << " update files\n";
  }
  return 0;
}

int render(const Args& argv) {
  cli::ArgParser args(
      "usv chart render",
      "Draws a chart (PNG) with a scale bar, edge ticks on a geo chart and, with --eval or "
      "--bag, every episode's path coloured by its outcome, with a legend; with --bag and "
      "--video, an episode video of the recording.");
  args.positional("CHART.yaml", "a map_server chart YAML");
  args.option("--eval", "RUN.json", "episodes to draw: a usv eval --json file");
  args.option("--bag", "FILE.mcap",
              "episodes to draw: a recording (usv bag record), file or folder");
  args.option("--video", "OUT.mp4", "with --bag: the recorded episodes as a video, step by step");
  args.option("--video-episodes", "N", "episodes in the video, from the first recorded", "1");
  args.option("--video-fps", "F", "frames (steps) per second of the video", "10");
  args.option("--scenario", "FILE.yaml", "burn this scenario's no_go_zones into the chart drawn");
  args.option("-o", "OUT.png", "the picture to write");
  args.option("--pixels-per-cell", "N",
              "pixels per chart cell (default: 6, fewer on a chart too large for that)");
  args.parse(argv);
  if (args.has("--eval") && args.has("--bag")) args.fail("--eval and --bag: give one of them");
  if (args.has("--video") && !args.has("--bag"))
    args.fail("--video needs --bag (usv eval --video draws a run as it happens)");
  if (!args.has("-o") && !args.has("--video"))
    args.fail("-o OUT.png is required (or --bag with --video)");
  args.get_output_file("-o");
  args.get_output_file("--video");
  auto chart = chart_io::load_chart(args.get("CHART.yaml"));
  if (const auto scenario_file = args.get_optional("--scenario")) {
    const auto sc = scenario::load_scenario(*scenario_file);
    chart.grid =
        scenario::burn_no_go_zones(chart.grid, sc.no_go_zones, chart.metadata.yaml_path, sc.file);
  }
  pictures::RenderOptions options;
  if (args.has("--pixels-per-cell")) {
    options.pixels_per_cell = args.get_int_in("--pixels-per-cell", 1);
    if (const auto problem = pictures::picture_size_problem(chart.grid.width(), chart.grid.height(),
                                                            options.pixels_per_cell);
        !problem.empty())
      args.fail("--pixels-per-cell: " + problem);
  }
  options.geo =
      chart_io::load_geo_bounds(args.get("CHART.yaml"), chart.grid.width(), chart.grid.height());
  options.title = chart.name;
  std::vector<pictures::DrawnPath> paths;
  if (const auto eval_file = args.get_optional("--eval")) {
    nlohmann::json run;
    try {
      std::ifstream in(*eval_file);
      if (!in) throw std::runtime_error("cannot open file");
      run = nlohmann::json::parse(in);
      for (const auto& j : run.at("episodes")) {
        const auto e = eval::episode_from_json(j);
        for (const auto& c : e.path) {
          if (!chart.grid.in_bounds(c)) {
            throw std::runtime_error("episode " + std::to_string(e.index) + " has cell (" +
                                     std::to_string(c.x) + ", " + std::to_string(c.y) +
                                     ") off this chart; is it the chart the run used?");
          }
        }
        paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal, std::to_string(e.index),
                         core::outcome_name(e.outcome)});
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(*eval_file + ": not a usv eval --json file: " + e.what());
    }
    options.title += " - " + run.value("planner", std::string("?")) + " (" +
                     run.value("knowledge", std::string("known")) + "), " +
                     std::to_string(paths.size()) + " episodes";
  }
  if (const auto bag_file = args.get_optional("--bag")) {
    const auto recorded = graph::read_recorded_episodes(*bag_file);
    if (recorded.episodes.empty())
      throw std::runtime_error(*bag_file + ": the recording holds no finished episode");
    for (const auto& e : recorded.episodes) {
      for (const auto& c : e.path) {
        if (!chart.grid.in_bounds(c)) {
          throw std::runtime_error(*bag_file + ": episode " + std::to_string(e.index) +
                                   " has cell (" + std::to_string(c.x) + ", " +
                                   std::to_string(c.y) + ") off " + args.get("CHART.yaml") +
                                   "; is it the chart the graph ran on?");
        }
      }
      paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal, std::to_string(e.index),
                       core::outcome_name(e.outcome)});
    }
    if (recorded.incomplete > 0)
      std::cerr << "[WARN] " << *bag_file << ": " << recorded.incomplete
                << " episode(s) recorded from their middle only are left out\n";
    options.title += " - " + std::filesystem::path(*bag_file).filename().string() + ", " +
                     std::to_string(paths.size()) + " episodes";
    if (const auto out = args.get_optional("--video")) {
      const double fps = args.get_double("--video-fps");
      if (!(fps > 0 && fps <= 120))
        args.fail("--video-fps: " + args.get("--video-fps") + " is not in (0, 120]");
      pictures::VideoOptions vo;
      vo.fps = fps;
      vo.hold_frames = static_cast<int>(std::lround(fps));
      vo.radar_range_m = recorded.radar_range_m;
      vo.title = chart.name;
      const auto n = std::min<std::size_t>(
          recorded.episodes.size(),
          static_cast<std::size_t>(args.get_int_at_least("--video-episodes", 1)));
      int last_episode = 0;
      for (std::size_t i = 0; i < n; ++i)
        last_episode = std::max(last_episode, recorded.episodes[i].index);
      // A planner run with --publish-belief left its belief and route in the recording.
      const auto views = graph::read_recorded_planner_views(*bag_file, chart.grid, last_episode);
      vo.belief_panel = !views.beliefs.empty();
      // The picture's 6 pixels a cell, or --pixels-per-cell; fewer where a frame would not fit.
      vo.pixels_per_cell = options.pixels_per_cell > 0
                               ? options.pixels_per_cell
                               : pictures::fitting_pixels_per_cell(
                                     (vo.belief_panel ? 2 : 1) * chart.grid.width(),
                                     chart.grid.height(), 6, pictures::kMaxVideoFramePixels);
      core::RadarConfig radar;
      radar.range_m = recorded.radar_range_m;
      pictures::EpisodeVideo video(chart.grid, *out, vo);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& e = recorded.episodes[i];
        // The belief as the planner held it: the recorded map, with the cells the radar has
        // shown so far marked seen (a scan shows every cell within range of the USV).
        core::BeliefMap belief;
        const core::Grid* belief_shown = nullptr;
        // One frame before each move and one at the end, as usv eval --video draws them; a
        // blocked last move leaves the USV where it was.
        for (int k = 0; k <= e.steps; ++k) {
          const std::size_t at =
              std::min<std::size_t>(static_cast<std::size_t>(k), e.path.size() - 1);
          pictures::EpisodeFrame f;
          f.episode = e.index;
          f.step = k;
          f.start = e.start;
          f.goal = e.goal;
          f.usv = e.path[at];
          f.trail.assign(e.path.begin(), e.path.begin() + static_cast<std::ptrdiff_t>(at) + 1);
          if (k == e.steps) f.outcome = core::outcome_name(e.outcome);
          if (const core::Grid* b = views.belief_at(e.index, k)) {
            if (b != belief_shown) {
              belief.reset(*b);
              for (const auto& c : f.trail) belief.observe(core::radar_scan(*b, c, radar), c);
              belief_shown = b;
            } else {
              belief.observe(core::radar_scan(*b, f.usv, radar), f.usv);
            }
            f.belief = &belief;
          }
          if (const auto* route = views.route_at(e.index, k)) f.route = *route;
          video.add(f);
        }
      }
      video.close();
      std::cout << "wrote " << *out << " (" << n << " episodes, " << video.frames() << " frames, "
                << video.width() << "x" << video.height() << ", " << video.codec() << ")\n";
    }
  }
  if (const auto out = args.get_optional("-o")) {
    pictures::render_chart_png(chart.grid, paths, *out, options);
    std::cout << "wrote " << *out << "\n";
  }
  return 0;
}

}  // namespace

int run_chart(const Args& args) {
  static const char* usage =
      "usage: usv chart SUBVERB [options]   (usv chart SUBVERB --help for each)\n\n"
      "subverbs:\n"
      "  make     a chart of any coast from GSHHG, on a UTM grid of square cells\n"
      "  import   a chart from a raster, vector or S-57 ENC file read by GDAL\n"
      "  info     size, water, connected water areas, lat/lon bounds, true cell size\n"
      "  render   a picture of the chart, with the paths of a usv eval run or a recording\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "make") return make(rest);
  if (args[0] == "import") return import(rest);
  if (args[0] == "info") return info(rest);
  if (args[0] == "render") return render(rest);
  std::cerr << "usv chart: unknown subverb \"" << args[0] << "\"\n" << usage;
  return 2;
}

}  // namespace usv::tools
