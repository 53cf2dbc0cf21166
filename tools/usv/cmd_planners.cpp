// usv planners: every planner plugin this build knows (the `plugin:` values of a
// planner config), each with its parameters as the plugin declares them.
#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "usv/cli/args.hpp"
#include "usv/config/param_table.hpp"
#include "usv/planning/registry.hpp"

namespace usv::tools {

int run_planners(const Args& argv) {
  cli::ArgParser args("usv planners",
                      "Lists every planner plugin with its parameters: type, default, range, doc.");
  args.positional("TYPE", "only this plugin", false);
  args.parse(argv);
  const auto& registry = planning::builtin_registry();
  std::vector<std::string> types = registry.types();
  if (auto only = args.get_optional("TYPE")) {
    if (std::find(types.begin(), types.end(), *only) == types.end()) {
      std::string known;
      for (const auto& t : types) known += (known.empty() ? "" : ", ") + t;
      args.fail("unknown planner type \"" + *only + "\" (known types: " + known + ")");
    }
    types = {*only};
  }
  for (const auto& type : types) {
    std::cout << type << ": " << registry.description(type) << "\n";
    const auto& params = registry.params(type);
    if (params.empty())
      std::cout << "    (no parameters)\n";
    else
      std::cout << config::format_params(params, "    ");
  }
  return 0;
}

}  // namespace usv::tools
