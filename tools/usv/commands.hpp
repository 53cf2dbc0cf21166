#pragma once
// The verbs of the `usv` command. Each takes the arguments after the verb and
// returns the process exit status; errors are thrown and reported by main.
#include <string>
#include <vector>

namespace usv::tools {

using Args = std::vector<std::string>;

int run_launch(const Args& args);
int run_eval(const Args& args);
int run_bag(const Args& args);
int run_train(const Args& args);
int run_chart(const Args& args);
int run_chart_generate(const Args& args);
int run_knowledge(const Args& args);
int run_suite(const Args& args);
int run_planners(const Args& args);
int run_security(const Args& args);

}  // namespace usv::tools
