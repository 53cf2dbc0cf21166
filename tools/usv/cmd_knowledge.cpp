// usv knowledge: builds a scenario's true and believed charts (its knowledge: block) and
// draws them against each other, so a person can see what the planners will not know.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/cli/args.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/pictures/knowledge_png.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::tools {

int run_knowledge(const Args& argv) {
  cli::ArgParser args(
      "usv knowledge",
      "Draws a scenario's believed chart against the true one (PNG) and counts the cells.");
  args.option("--scenario", "FILE.yaml", "scenario: chart and knowledge: block", std::nullopt,
              true);
  args.option("--chart", "FILE.yaml", "chart, replacing the scenario's");
  args.option("-o", "OUT.png", "where to write the picture", std::nullopt, true);
  args.option("--seed", "S", "knowledge seed (default: the knowledge block's)");
  args.parse(argv);
  args.get_output_file("-o");

  const auto scenario = scenario::load_scenario(args.get("--scenario"));
  auto chart_path = scenario.chart_path;
  if (auto chart = args.get_optional("--chart")) {
    chart_path = *chart;
  } else if (scenario.chart_paths.size() > 1) {
    args.fail("scenario " + scenario.file + " lists " +
              std::to_string(scenario.chart_paths.size()) +
              " charts; choose one with --chart FILE.yaml");
  }
  auto config = scenario.knowledge;
  if (args.has("--seed"))
    config.seed = static_cast<std::uint64_t>(args.get_int_at_least("--seed", 0));
  const auto chart = chart_io::load_chart(chart_path);
  const auto world = knowledge::make_world(
      std::make_shared<const core::Grid>(scenario::burn_no_go_zones(
          chart.grid, scenario.no_go_zones, chart.metadata.yaml_path, scenario.file)),
      config, scenario.file, chart.metadata.yaml_path);

  const auto n = knowledge::count_cells(*world.truth, *world.believed);
  std::string title = chart.name + " - knowledge: " + knowledge::to_string(config.mode);
  if (config.mode == knowledge::KnowledgeMode::kPartial)
    title += ", seed " + std::to_string(config.seed);
  std::cout << title << " (" << chart.grid.width() << "x" << chart.grid.height() << " cells)\n";
  const std::pair<const char*, int> rows[] = {{"water", n.water},
                                              {"land", n.land},
                                              {"phantom land", n.phantom_land},
                                              {"uncharted land", n.uncharted_land},
                                              {"unknown", n.unknown}};
  for (const auto& [name, count] : rows)
    std::cout << "  " << std::left << std::setw(16) << name << count << "\n";

  const auto out = args.get("-o");
  pictures::write_knowledge_png(*world.truth, *world.believed, out, {0, title});
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace usv::tools
