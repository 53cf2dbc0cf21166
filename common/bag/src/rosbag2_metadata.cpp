#include "rosbag2_metadata.hpp"

#include <algorithm>
#include <sstream>

namespace usv::bag {

namespace {

// A YAML double-quoted scalar (the QoS profile string holds newlines).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string offered_qos_profiles_yaml(const ChannelQos& qos) {
  const int history = qos.history == History::kKeepAll ? 2 : 1;
  const int reliability = qos.reliability == Reliability::kReliable ? 1 : 2;
  const int durability = qos.durability == Durability::kVolatile ? 2 : 1;
  const std::string infinite = "\n    sec: 2147483647\n    nsec: 4294967295";
  std::ostringstream out;
  out << "- history: " << history << "\n  depth: " << (history == 2 ? 0u : qos.depth)
      << "\n  reliability: " << reliability << "\n  durability: " << durability
      << "\n  deadline:" << infinite << "\n  lifespan:" << infinite
      << "\n  liveliness: 1\n  liveliness_lease_duration:" << infinite
      << "\n  avoid_ros_namespace_conventions: false";
  return out.str();
}

std::string rosbag2_metadata_yaml(const std::vector<Rosbag2File>& files,
                                  const std::vector<Rosbag2Topic>& topics, int indent) {
  Timestamp start = 0, end = 0;
  std::uint64_t count = 0;
  bool any = false;
  for (const Rosbag2File& f : files) {
    count += f.message_count;
    if (f.message_count == 0) continue;
    start = any ? std::min(start, f.start_time) : f.start_time;
    end = any ? std::max(end, f.end_time) : f.end_time;
    any = true;
  }
  const std::string p(static_cast<std::size_t>(indent), ' ');
  std::ostringstream out;
  out << p << "version: 5\n"
      << p << "storage_identifier: mcap\n"
      << p << "duration:\n"
      << p << "  nanoseconds: " << (end - start) << "\n"
      << p << "starting_time:\n"
      << p << "  nanoseconds_since_epoch: " << start << "\n"
      << p << "message_count: " << count << "\n"
      << p << "topics_with_message_count:" << (topics.empty() ? " []" : "") << "\n";
  for (const Rosbag2Topic& t : topics) {
    out << p << "  - topic_metadata:\n"
        << p << "      name: " << t.name << "\n"
        << p << "      type: " << t.type << "\n"
        << p << "      serialization_format: cdr\n"
        << p << "      offered_qos_profiles: " << quoted(offered_qos_profiles_yaml(t.qos)) << "\n"
        << p << "    message_count: " << t.message_count << "\n";
  }
  // Chunk compression is inside the MCAP files, so rosbag2 names no bag compression.
  out << p << "compression_format: \"\"\n" << p << "compression_mode: \"\"\n";
  out << p << "relative_file_paths:" << (files.empty() ? " []" : "") << "\n";
  for (const Rosbag2File& f : files) out << p << "  - " << f.path << "\n";
  out << p << "files:" << (files.empty() ? " []" : "") << "\n";
  for (const Rosbag2File& f : files) {
    out << p << "  - path: " << f.path << "\n"
        << p << "    starting_time:\n"
        << p << "      nanoseconds_since_epoch: " << f.start_time << "\n"
        << p << "    duration:\n"
        << p << "      nanoseconds: " << (f.end_time - f.start_time) << "\n"
        << p << "    message_count: " << f.message_count << "\n";
  }
  return out.str();
}

}  // namespace usv::bag
