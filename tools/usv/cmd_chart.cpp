// usv chart: what a chart holds. `info` prints its size, water, connected water areas
// and, for a geo chart, its bounds and true cell size.
#include <iostream>

#include "commands.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/cli/args.hpp"

namespace usv::tools {

namespace {

int chart_info(const Args& argv) {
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

}  // namespace

int run_chart(const Args& args) {
  static const char* usage =
      "usage: usv chart SUBVERB [options]   (usv chart SUBVERB --help for each)\n\n"
      "subverbs:\n"
      "  info     size, water, connected water areas, lat/lon bounds, true cell size\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "info") return chart_info(rest);
  std::cerr << "usv chart: unknown subverb \"" << args[0] << "\"\n" << usage;
  return 2;
}

}  // namespace usv::tools
