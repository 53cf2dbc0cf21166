// libFuzzer target for the chart loader (map_server YAML + image). An input is the YAML text,
// then a line "#IMAGE", then the bytes of the image, written as image.bin (the seed YAMLs name
// it), so the fuzzer mutates both the keys and the pixels. Any input must load or fail with
// config::ConfigError or chart_io::ChartError; anything else escapes as a crash.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/config/config_node.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = usv::fuzz::as_text(data, size);
  static constexpr std::string_view kMarker = "\n#IMAGE\n";
  const std::size_t split = input.find(kMarker);
  const std::string_view yaml = input.substr(0, split);
  const std::string_view image =
      split == std::string_view::npos ? std::string_view() : input.substr(split + kMarker.size());
  usv::fuzz::write_file("image.bin", image);
  const auto path = usv::fuzz::write_file("chart.yaml", yaml);
  try {
    usv::chart_io::load_chart(path);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::chart_io::ChartError&) {
  }
  return 0;
}
