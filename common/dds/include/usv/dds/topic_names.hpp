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

namespace usv::dds::relative_topics {
// The graph's topics by their relative ROS names, which each node resolves in its namespace
// (usv::names::NameResolver): in the default namespace /usv they are exactly qos.hpp's
// topics:: names ("chart" -> /usv/chart -> rt/usv/chart). /rosout stays absolute: one log for
// every vessel, as in ROS 2.
constexpr const char* kChart = "chart";
constexpr const char* kGoal = "goal";
constexpr const char* kState = "state";
constexpr const char* kRadar = "radar";
constexpr const char* kCmd = "cmd";
constexpr const char* kEpisode = "episode";
constexpr const char* kPlan = "plan";
constexpr const char* kBelief = "belief";
constexpr const char* kFix = "fix";
}  // namespace usv::dds::relative_topics
