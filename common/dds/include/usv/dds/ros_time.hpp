#pragma once
#include <chrono>

#include "builtin_interfaces/msg/Time.h"

namespace usv::dds {

// Wall-clock time as builtin_interfaces/Time (ROS 2's system time).
inline builtin_interfaces::msg::Time now_msg() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(ns / 1000000000LL));
  t.nanosec(static_cast<std::uint32_t>(ns % 1000000000LL));
  return t;
}

}  // namespace usv::dds
