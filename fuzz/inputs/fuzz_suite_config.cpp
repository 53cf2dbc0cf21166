// libFuzzer target for zero-shot suite files (config/suites/*.yaml, `usv suite --config`): any
// input must load or fail with the project's typed errors; anything else escapes as a crash.
// Nothing is run: the suite names scenarios and planners by path, which the verb loads later.
#include <cstdint>

#include "fuzz_support.hpp"
#include "usv/config/config_node.hpp"
#include "usv/eval/suite.hpp"
#include "usv/knowledge/knowledge.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = usv::fuzz::write_file("suite.yaml", usv::fuzz::as_text(data, size));
  try {
    usv::eval::load_suite_config(path);
  } catch (const usv::config::ConfigError&) {
  } catch (const usv::knowledge::KnowledgeError&) {
  }
  return 0;
}
