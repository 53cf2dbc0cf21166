#pragma once
// Which topics of a graph or a recording `usv bag record` and `play` take: every one, names, and
// ECMAScript expressions matched against both the DDS and the ROS name (rosbag2's -e and -x).
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace usv::bag {

// Every topic (record's -a; play without names or -e), names (DDS "rt/usv/chart" or ROS "/usv/chart"), and
// ECMAScript expressions matched against both names (-e, then -x to leave some out).
class TopicFilter {
 public:
  // Throws std::regex_error for a bad expression and std::runtime_error when it would match
  // nothing.
  TopicFilter(bool all_topics, const std::vector<std::string>& topics,
              const std::string& include_regex, const std::string& exclude_regex);

  bool wanted(const std::string& dds_topic) const;

 private:
  bool all_topics_;
  std::set<std::string> topics_;  // DDS names
  std::optional<std::regex> include_, exclude_;
};

}  // namespace usv::bag
