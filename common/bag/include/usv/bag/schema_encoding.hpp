#pragma once

#include <optional>
#include <string>

namespace usv::bag {

// How a recording describes its types and names its channels.
// kRos2Msg: as rosbag2's MCAP storage plugin writes (profile "ros2", schemas `ros2msg` named
// "nav_msgs/msg/OccupancyGrid", `offered_qos_profiles`, a `rosbag2` Metadata record), which
// ROS 2 and Foxglove take as their own. kOmgIdl: one OMG IDL text per schema, named
// "nav_msgs::msg::OccupancyGrid" (Foxglove's omgidl decoder looks the root up by that name).
// Either way channels carry the ROS topic names ("/usv/chart") and `cdr` messages.
enum class SchemaEncoding { kRos2Msg, kOmgIdl };

// "ros2msg" / "omgidl": the MCAP Schema record's encoding field.
inline const char* to_string(SchemaEncoding e) {
  return e == SchemaEncoding::kRos2Msg ? "ros2msg" : "omgidl";
}

inline std::optional<SchemaEncoding> parse_schema_encoding(const std::string& s) {
  if (s == "ros2msg") return SchemaEncoding::kRos2Msg;
  if (s == "omgidl") return SchemaEncoding::kOmgIdl;
  return std::nullopt;
}

}  // namespace usv::bag
