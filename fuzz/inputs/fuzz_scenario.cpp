// libFuzzer target for scenario files. The input is the scenario YAML; a tiny chart
// (chart.yaml, see fuzz_support.hpp) sits beside it for the seeds to name. Any input must load
// or fail with the project's typed errors; anything else escapes as a crash.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/config/config_node.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/scenario/scenario.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  usv::fuzz::write_tiny_chart();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("scenario.yaml", usv::fuzz::as_text(data, size));
  try {
    usv::scenario::load_scenario(path);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::chart_io::ChartError&) {
  } catch (const usv::geo::GeoError&) {
  }
  return 0;
}
