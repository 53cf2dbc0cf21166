#pragma once

// What rosbag2 keeps beside the messages, in the YAML forms its MCAP storage plugin and its
// metadata.yaml use, so `ros2 bag info / play` (Humble, Jazzy) take our recordings as their own:
// a topic's `offered_qos_profiles` (channel metadata) and the bag's BagMetadata (metadata.yaml's
// `rosbag2_bagfile_information`, and the `serialized_metadata` of each file's `rosbag2` Metadata
// record). Version 5 of BagMetadata: the newest without `type_description_hash` (version 7+),
// which Humble cannot write and Jazzy does not require.

#include <cstdint>
#include <string>
#include <vector>

#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_types.hpp"

namespace usv::bag {

// The Metadata record rosbag2 writes into each MCAP file, and its keys.
inline constexpr const char* kRosbag2MetadataName = "rosbag2";
inline constexpr const char* kRosbag2SerializedMetadataKey = "serialized_metadata";
inline constexpr const char* kRosbag2DistroKey = "ROS_DISTRO";
// Our standard messages match Humble's definitions (NavSatStatus without Jazzy's STATUS_UNKNOWN).
inline constexpr const char* kRosbag2Distro = "humble";

// One writer's QoS as rosbag2 stores it: a YAML list with one entry, rmw enum values as numbers
// (history 1 keep_last / 2 keep_all, reliability 1 reliable / 2 best_effort, durability 1
// transient_local / 2 volatile, liveliness 1 automatic), Fast DDS's infinite durations as
// rmw reports them (2147483647 s, 4294967295 ns). Jazzy also reads this numeric form.
std::string offered_qos_profiles_yaml(const ChannelQos& qos);

struct Rosbag2Topic {
  std::string name;  // ROS name, "/usv/chart"
  std::string type;  // "nav_msgs/msg/OccupancyGrid"
  ChannelQos qos;
  std::uint64_t message_count = 0;
};

struct Rosbag2File {
  std::string path;  // relative to the bag folder
  Timestamp start_time = 0;
  Timestamp end_time = 0;
  std::uint64_t message_count = 0;
};

// BagMetadata of the files, their topics and counts (totals and times from the files).
// `indent` spaces before every line (metadata.yaml nests it under rosbag2_bagfile_information).
std::string rosbag2_metadata_yaml(const std::vector<Rosbag2File>& files,
                                  const std::vector<Rosbag2Topic>& topics, int indent);

}  // namespace usv::bag
