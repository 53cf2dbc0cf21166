// libFuzzer target for launch files: any input must load or fail with config::ConfigError or
// launch::LaunchError; anything else escapes as a crash. Nothing is started.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/launch/launch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("launch.yaml", usv::fuzz::as_text(data, size));
  usv::launch::SubstitutionContext ctx;
  ctx.share_dir = "/share";
  ctx.bin_dir = "/bin";
  ctx.out_dir = "/out";
  ctx.argument_overrides = {{"episodes", "3"}};
  try {
    usv::launch::load_launch_file(path, ctx);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::launch::LaunchError&) {
  }
  return 0;
}
