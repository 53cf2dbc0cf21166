#pragma once
#include <optional>
#include <string>

namespace usv::dds {

// The DDS domain: --domain if given, else ROS_DOMAIN_ID, else 0, as ROS 2 does.
// Throws std::invalid_argument naming the source for a value outside 0..232.
int resolve_domain_id(const std::optional<std::string>& cli_value);

}  // namespace usv::dds
