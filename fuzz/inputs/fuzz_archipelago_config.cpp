// libFuzzer target for archipelago settings (`usv chart-generate --config FILE`, and the
// archipelago block of a chart that verb wrote): any input must load or fail with the
// project's typed errors. Settings that load and make a small chart (at most 4,096 cells and
// 64 features of a kind, so that a run stays well inside libFuzzer's time limit) are also
// generated, seed 1: the generator must not crash on what the reader accepts.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/archipelago/archipelago.hpp"
#include "usv/config/config_node.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("archipelago.yaml", usv::fuzz::as_text(data, size));
  usv::archipelago::ArchipelagoConfig config;
  try {
    // As the verb reads it: a mapping of settings, or a chart's archipelago block.
    const auto node = usv::config::ConfigNode::load_file(path);
    if (!node.is_map()) return 0;
    config = usv::archipelago::read_archipelago_config(
        node.has("archipelago") ? node.child("archipelago") : node);
  } catch (const usv::config::ConfigError&) {
    return 0;
  }
  const long long cells = static_cast<long long>(config.width) * config.height;
  if (cells <= 4096 && config.channels <= 64 && config.bays <= 64 && config.rocks <= 64) {
    usv::archipelago::make_archipelago(config, 1);
  }
  return 0;
}
