// usv chart-generate: writes a procedural archipelago (common/archipelago) as a map_server
// chart, NAME.yaml + NAME.png, that every chart reader of the project loads.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "usv/archipelago/archipelago.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/cli/args.hpp"
#include "usv/core/components.hpp"
#include "usv/pictures/chart_render.hpp"

namespace usv::tools {

namespace {

// White water, black land, image row 0 the northern row: what config/charts/*.png hold.
void write_chart_image(const core::Grid& grid, const std::filesystem::path& path) {
  cv::Mat image(grid.height(), grid.width(), CV_8UC1);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      image.at<std::uint8_t>(grid.height() - 1 - y, x) = grid.is_water({x, y}) ? 255 : 0;
    }
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write " + path.string());
}

void write_chart_yaml(const std::filesystem::path& path, const std::string& image,
                      const archipelago::ArchipelagoConfig& c, std::uint64_t seed) {
  std::ostringstream out;
  out << std::boolalpha << std::setprecision(12);
  out << "# Procedural archipelago (common/archipelago) made by usv chart-generate:\n"
         "# usv chart-generate --seed "
      << seed << " --config THIS.yaml -o NAME.yaml remakes it.\n"
      << "image: " << image << "\n"
      << "resolution: " << c.resolution_m << "\n"
      << "origin: [0.0, 0.0, 0.0]\n"
         "negate: 0\n"
         "occupied_thresh: 0.65\n"
         "free_thresh: 0.196\n"
         "mode: trinary\n"
      << "seed: " << seed << "\n"
      << "archipelago:\n"
      << "  width: " << c.width << "\n"
      << "  height: " << c.height << "\n"
      << "  resolution_m: " << c.resolution_m << "\n"
      << "  land_share: " << c.land_share << "\n"
      << "  feature_cells: " << c.feature_cells << "\n"
      << "  channels: " << c.channels << "\n"
      << "  bays: " << c.bays << "\n"
      << "  rocks: " << c.rocks << "\n"
      << "  land_border: " << c.land_border << "\n";
  std::ofstream file(path);
  file << out.str();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int run_chart_generate(const Args& argv) {
  cli::ArgParser args("usv chart-generate",
                      "Writes a procedural archipelago chart (map_server YAML + PNG) from a seed.");
  args.option("--seed", "S", "seed: the same seed and settings give the same chart", std::nullopt,
              true);
  args.option("--config", "FILE.yaml",
              "generator settings: width, height, resolution_m, land_share, feature_cells, "
              "channels, bays, rocks, land_border (or a chart this verb wrote)");
  args.option("--width", "W", "cells west to east (default 140)");
  args.option("--height", "H", "cells south to north (default 110)");
  args.option("--cell", "M", "metres per cell (default 250)");
  args.option("--land-share", "X", "target share of land cells, 0 to 0.8 (default 0.30)");
  args.option("--feature-cells", "F", "typical island size in cells (default 12)");
  args.option("--channels", "N", "narrow channels cut through land (default 3)");
  args.option("--bays", "N", "U-shaped dead-end bays (default 4)");
  args.option("--rocks", "N", "single-cell rocks in open water (default 20)");
  args.flag("--land-border", "a mainland along one edge (which one: from the seed)");
  args.option("-o", "NAME.yaml", "chart to write; the image goes beside it as NAME.png",
              std::nullopt, true);
  args.option("--preview", "OUT.png", "also draw the chart in colour, 4 pixels per cell");
  args.parse(argv);

  archipelago::ArchipelagoConfig config;
  if (auto file = args.get_optional("--config")) {
    const auto node = config::ConfigNode::load_file(*file);
    if (!node.is_map())
      node.fail("", "expected a mapping of archipelago settings (width, height, ...)");
    // A chart this verb wrote keeps its settings in an archipelago block.
    config = archipelago::read_archipelago_config(
        node.has("archipelago") ? node.child("archipelago") : node);
  }
  if (args.has("--width")) config.width = args.get_int_in("--width", 1);
  if (args.has("--height")) config.height = args.get_int_in("--height", 1);
  if (args.has("--cell")) config.resolution_m = args.get_double("--cell");
  if (args.has("--land-share")) config.land_share = args.get_double("--land-share");
  if (args.has("--feature-cells")) config.feature_cells = args.get_double("--feature-cells");
  if (args.has("--channels")) config.channels = args.get_int_in("--channels", 0);
  if (args.has("--bays")) config.bays = args.get_int_in("--bays", 0);
  if (args.has("--rocks")) config.rocks = args.get_int_in("--rocks", 0);
  if (args.flag_set("--land-border")) config.land_border = true;
  try {
    archipelago::validate(config);
  } catch (const std::invalid_argument& e) {
    args.fail(e.what());
  }
  const auto seed = static_cast<std::uint64_t>(args.get_int_at_least("--seed", 0));
  const std::filesystem::path yaml_path = args.get("-o");
  if (yaml_path.extension() != ".yaml")
    args.fail("-o must name a .yaml file, got " + yaml_path.string());

  archipelago::ArchipelagoStats stats;
  const core::Grid grid = archipelago::make_archipelago(config, seed, &stats);

  // The error_code overload: a folder the file system refuses (a name over NAME_MAX, a path
  // through a file) would otherwise escape as filesystem_error, naming no option.
  if (yaml_path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(yaml_path.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("-o " + yaml_path.string() + ": cannot create its folder (" +
                               ec.message() + ")");
    }
  }
  const std::string image = yaml_path.stem().string() + ".png";
  write_chart_image(grid, yaml_path.parent_path() / image);
  write_chart_yaml(yaml_path, image, config, seed);

  // Read it back the way every user will: the file must hold exactly this grid.
  const auto chart = chart_io::load_chart(yaml_path);
  if (chart.grid.occupancy() != grid.occupancy() || chart.grid.width() != grid.width()) {
    throw std::runtime_error("the chart read back from " + yaml_path.string() +
                             " differs from the one generated");
  }
  const core::WaterComponents components(grid, core::MotionRules{});
  std::cout << "wrote " << yaml_path.string() << " (" << grid.width() << " x " << grid.height()
            << " cells of " << config.resolution_m << " m, seed " << seed << "): land "
            << std::fixed << std::setprecision(3) << stats.land_share << ", " << components.count()
            << " water component(s); " << stats.channels << "/" << config.channels << " channels, "
            << stats.bays << "/" << config.bays << " bays, " << stats.rocks << "/" << config.rocks
            << " rocks, " << stats.joined_pockets << " water bodies joined, "
            << stats.filled_pockets << " pockets filled\n";
  if (auto preview = args.get_optional("--preview")) {
    pictures::RenderOptions picture;  // a generated chart has no place on Earth: no geo ticks
    picture.pixels_per_cell = pictures::fitting_pixels_per_cell(grid.width(), grid.height(), 4);
    picture.title = chart.name + " (seed " + std::to_string(seed) + ")";
    pictures::render_chart_png(grid, {}, *preview, picture);
    std::cout << "wrote " << *preview << "\n";
  }
  return 0;
}

}  // namespace usv::tools
