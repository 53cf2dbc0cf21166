// libFuzzer target for experiment files (`usv train --experiment FILE`: several training
// configs over several seeds, config/experiments/exp5.yaml and the like): any input must load
// or fail with the project's typed errors. Nothing is trained; the configs it names are
// loaded when the verb runs them (and fuzz_train_config covers those).
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/rl/training_run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("experiment.yaml", usv::fuzz::as_text(data, size));
  try {
    usv::rl::load_experiment(path);
  } catch (const usv::config::ConfigError&) {
  }
  return 0;
}
