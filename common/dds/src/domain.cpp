#include "usv/dds/domain.hpp"

#include <cstdlib>
#include <stdexcept>

namespace usv::dds {

namespace {
int parse_domain(const std::string& text, const std::string& source) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  // 232 is the largest id whose RTPS ports fit in 16 bits with the default port rules.
  if (text.empty() || *end != '\0' || v < 0 || v > 232) {
    throw std::invalid_argument(source + ": expected a DDS domain id 0..232, got \"" + text + "\"");
  }
  return static_cast<int>(v);
}
}  // namespace

int resolve_domain_id(const std::optional<std::string>& cli_value) {
  if (cli_value) return parse_domain(*cli_value, "--domain");
  if (const char* env = std::getenv("ROS_DOMAIN_ID"); env && *env) return parse_domain(env, "ROS_DOMAIN_ID");
  return 0;
}

}  // namespace usv::dds
