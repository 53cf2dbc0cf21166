#pragma once
// ROS 2 topic names and the DDS topic names that carry them: ROS 2 puts "rt/" in front
// of a topic ("/usv/chart" travels as "rt/usv/chart"). Names without the ROS form pass
// through unchanged, so a plain DDS topic ("square") stays itself both ways.
#include <string>

namespace usv::dds {

// "/usv/chart" -> "rt/usv/chart"; "rt/usv/chart" and "square" unchanged.
inline std::string dds_topic_name(const std::string& name) {
  return !name.empty() && name[0] == '/' ? "rt" + name : name;
}

// "rt/usv/chart" -> "/usv/chart"; "/usv/chart" and "square" unchanged.
inline std::string ros_topic_name(const std::string& dds_name) {
  return dds_name.rfind("rt/", 0) == 0 ? dds_name.substr(2) : dds_name;
}

}  // namespace usv::dds
