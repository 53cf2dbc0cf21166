// usv: the project's command line, in the ROS 2 manner (`usv launch`, `usv eval`, ...).
#include <cstring>
#include <functional>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "usv/cli/guarded_main.hpp"
#include "usv/rl/policy_planner.hpp"

namespace {

struct Verb {
  std::function<int(const usv::tools::Args&)> run;
  const char* summary;
};

const std::map<std::string, Verb>& verbs() {
  static const std::map<std::string, Verb> table = {
      {"launch", {usv::tools::run_launch, "start a graph of nodes from a launch file"}},
      {"eval", {usv::tools::run_eval, "run a planner over episodes in process, write JSON"}},
      {"bag", {usv::tools::run_bag, "record, inspect, recover and play MCAP recordings of topics"}},
      {"train",
       {usv::tools::run_train,
        "train a learner (CNN-PPO, PPO, DQN, SAC): model, metrics, curve, summary"}},
      {"chart",
       {usv::tools::run_chart,
        "charts of real coasts: make one from GSHHG on a UTM grid (make), describe (info) or draw "
        "one (render)"}},
      {"chart-generate",
       {usv::tools::run_chart_generate,
        "write a procedural archipelago chart (map_server YAML + PNG) from a seed"}},
      {"suite",
       {usv::tools::run_suite,
        "planners x charts x knowledge modes on the same pairs: Markdown, JSON, PNGs"}},
      {"knowledge",
       {usv::tools::run_knowledge, "draw a scenario's believed chart against the true one (PNG)"}},
      {"planners",
       {usv::tools::run_planners,
        "list every planner plugin with its parameters (defaults, ranges, docs)"}},
      {"security",
       {usv::tools::run_security,
        "DDS Security keystores the SROS2 way: create-keystore, create-enclave, list-enclaves"}},
  };
  return table;
}

void print_usage() {
  std::cout << "usage: usv VERB [options]   (usv VERB --help for each)\n\nverbs:\n";
  for (const auto& [name, verb] : verbs())
    std::cout << "  " << name << "\t" << verb.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  usv::rl::register_policy_planner();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  const auto it = verbs().find(argv[1]);
  if (it == verbs().end()) {
    std::cerr << "usv: unknown verb \"" << argv[1] << "\"\n";
    print_usage();
    return 2;
  }
  const usv::tools::Args args(argv + 2, argv + argc);
  return usv::cli::guarded_main((std::string("usv ") + argv[1]).c_str(),
                                [&] { return it->second.run(args); });
}
