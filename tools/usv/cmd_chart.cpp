// usv chart: charts of real coasts. `make` rasterises the GSHHG shoreline of any region
// onto a UTM grid; `info` prints a chart's size, water, connected water areas and, for a
// geo chart, its bounds and true cell size.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_make/gshhg_chart.hpp"
#include "usv/cli/args.hpp"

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
  if (args.flag_set("--json")) {
    std::cout << chart_io::to_json(info).dump(2) << "\n";
  } else {
    std::cout << chart_io::format_chart_info(info);
  }
  return 0;
}

int make(const Args& argv) {
  cli::ArgParser args("usv chart make",
                      "Makes a chart of any coast from the GSHHG full-resolution shoreline (Debian gmt + "
                      "gmt-gshhg-full), on the UTM grid of the region's centre with square cells.");
  args.option("--region", "W/E/S/N", "degrees, west and south negative (GMT's -R order)", std::nullopt, true);
  args.option("--cell", "M", "cell size in metres", std::nullopt, true);
  args.option("-o", "NAME.yaml", "the chart YAML to write (NAME.png goes beside it)", std::nullopt, true);
  args.option("--max-cells", "N", "largest grid side allowed", "4096");
  args.parse(argv);
  const auto region = chart_make::parse_region(args.get("--region"));
  const double cell = args.get_double("--cell");
  const auto grid = chart_make::plan_utm_grid(region, cell, static_cast<int>(args.get_int("--max-cells", 2)));
  const auto mask = chart_make::make_land_mask(region, grid);
  std::string command = "usv chart make --region " + args.get("--region") + " --cell " + args.get("--cell") + " -o " +
                        std::filesystem::path(args.get("-o")).filename().string();
  chart_make::write_chart(mask, args.get("-o"), command);
  std::cout << "wrote " << args.get("-o") << ": " << grid.width << " x " << grid.height << " cells of " << cell
            << " m, UTM zone " << grid.zone << (grid.north ? "N" : "S") << " (EPSG:" << grid.epsg << "), "
            << static_cast<int>(100.0 * mask.land_share() + 0.5) << " % land\n";
  return 0;
}

}  // namespace

int run_chart(const Args& args) {
  static const char* usage =
      "usage: usv chart SUBVERB [options]   (usv chart SUBVERB --help for each)\n\n"
      "subverbs:\n"
      "  make     a chart of any coast from GSHHG, on a UTM grid of square cells\n"
      "  info     size, water, connected water areas, lat/lon bounds, true cell size\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "make") return make(rest);
  if (args[0] == "info") return info(rest);
  std::cerr << "usv chart: unknown subverb \"" << args[0] << "\"\n" << usage;
  return 2;
}

}  // namespace usv::tools
