// libFuzzer target for model files (safetensors, common/nn/README.md "Model file"): the file is
// read, then every network it names is built from its architecture and parameters. Any input
// must load or fail with nn::ModelFileError; anything else escapes as a crash.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/nn/model_file.hpp"
#include "usv/nn/safetensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("model.safetensors", usv::fuzz::as_text(data, size));
  try {
    const usv::nn::SafetensorsFile file = usv::nn::load_safetensors(path.string());
    for (const std::string& name : usv::nn::network_names(file)) usv::nn::load_network(file, name);
  } catch (const usv::nn::ModelFileError&) {
  }
  return 0;
}
