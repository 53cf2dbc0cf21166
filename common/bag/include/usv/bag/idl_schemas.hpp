#pragma once

#include <optional>
#include <string>
#include <vector>

// Schema texts for MCAP files, built from the project's idl/ folder (embedded at build time), so
// ROS 2, Foxglove and the reference readers decode our topics without our code: `ros2msg` (.msg
// text, what rosbag2's MCAP plugin writes) and `omgidl` (one IDL text).
namespace usv::bag {

// "usv_msgs::msg::dds_::UsvState_" (fastddsgen -typeros2) -> "usv_msgs/msg/UsvState".
// A name without the ROS 2 "dds_::" / trailing "_" mangling maps "a::b::C" -> "a/b/C".
std::string ros_name_from_dds_type(const std::string& dds_type_name);

// Every type of idl/, "pkg/msg/Name", in name order.
std::vector<std::string> idl_type_names();

// One IDL text defining `ros_name` ("pkg/msg/Name") and every type it uses, dependencies first,
// with #include lines, include guards and comments removed. nullopt when the type (or one of
// its dependencies) is not in idl/.
std::optional<std::string> omgidl_schema_text(const std::string& ros_name);

// The .msg text of one type of idl/, converted from its IDL: constants first (`uint8 GOAL=1`),
// then one line per field in IDL order (`std_msgs/Header header`, `int8[] data`,
// `float64[9] position_covariance`), trailing IDL comments kept as `# ...`. nullopt when the type
// is not in idl/ or uses IDL this converter does not know (it knows what idl/ uses: primitives,
// strings, scoped struct types, sequence<T>, sequence<T, N>, T name[N], uint8 constants modules).
std::optional<std::string> ros2msg_text(const std::string& ros_name);

// The ros2msg schema text of `ros_name` with every type it uses, as rosbag2's
// MessageDefinitionCache concatenates them: the root's text, then each dependency not seen yet
// after "\n" + 80 '=' + "\nMSG: pkg/Type\n", depth first, a type's dependencies in name order.
// nullopt when any of them is missing.
std::optional<std::string> ros2msg_schema_text(const std::string& ros_name);

}  // namespace usv::bag
