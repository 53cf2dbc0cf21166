// libFuzzer target for planner configs (config/planners/*.yaml), through the registry that
// the nodes and `usv eval` use, the learned `policy` planner included. Any input must make a
// planner or fail with the project's typed errors; anything else escapes as a crash.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/planning/registry.hpp"
#include "usv/rl/observation.hpp"
#include "usv/rl/policy_planner.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  usv::rl::register_policy_planner();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("planner.yaml", usv::fuzz::as_text(data, size));
  try {
    usv::planning::make_planner(path.string(), std::nullopt);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::planning::UnknownPlannerError&) {
  } catch (const usv::nn::ModelFileError&) {
  } catch (const usv::rl::ObservationSpecError&) {
  }
  return 0;
}
