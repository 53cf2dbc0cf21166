#pragma once

#include <optional>
#include <string>

// OMG IDL schema texts for MCAP `omgidl` schemas, built from the project's idl/ folder (embedded
// at build time), so Foxglove and the reference readers decode our topics without our code.
namespace usv::bag {

// "usv_msgs::msg::dds_::UsvState_" (fastddsgen -typeros2) -> "usv_msgs/msg/UsvState".
// A name without the ROS 2 "dds_::" / trailing "_" mangling maps "a::b::C" -> "a/b/C".
std::string ros_name_from_dds_type(const std::string& dds_type_name);

// One IDL text defining `ros_name` ("pkg/msg/Name") and every type it uses, dependencies first,
// with #include lines, include guards and comments removed. nullopt when the type (or one of
// its dependencies) is not in idl/.
std::optional<std::string> omgidl_schema_text(const std::string& ros_name);

}  // namespace usv::bag
