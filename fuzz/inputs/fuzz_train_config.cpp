// libFuzzer target for training configs (config/train/*.yaml): any input must load or fail with
// the project's typed errors; anything else escapes as a crash. Nothing is trained.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/rl/observation.hpp"
#include "usv/rl/train_config.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  usv::fuzz::write_tiny_scenario();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("train.yaml", usv::fuzz::as_text(data, size));
  try {
    usv::rl::load_train_config(path);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::nn::ModelFileError&) {
  } catch (const usv::rl::ObservationSpecError&) {
  }
  return 0;
}
