#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "usv/bag/mcap_types.hpp"

// The QoS a recorder saw on a topic, stored in the MCAP Channel metadata so that a player can
// offer the same QoS again (a transient-local "latched" topic must be replayed as one, or late
// joiners miss it). Kept DDS-free: the DDS layer maps these to Fast DDS QoS values.
namespace usv::bag {

enum class Durability { kVolatile, kTransientLocal, kTransient, kPersistent };
enum class Reliability { kBestEffort, kReliable };
enum class History { kKeepLast, kKeepAll };

// Channel metadata keys. Values are lower-case words as in the enums, depth is decimal.
inline constexpr const char* kQosDurabilityKey = "durability";    // volatile|transient_local|...
inline constexpr const char* kQosReliabilityKey = "reliability";  // best_effort|reliable
inline constexpr const char* kQosHistoryKey = "history";          // keep_last|keep_all
inline constexpr const char* kQosDepthKey = "history_depth";      // e.g. "10"
// The type name the DDS writer registered (fastddsgen -typeros2: "std_msgs::msg::dds_::Header_"),
// which a player must register again to be matched by the original subscribers.
inline constexpr const char* kDdsTypeNameKey = "dds_type_name";
// The ROS-style name ("std_msgs/msg/Header"), for people and ROS tools.
inline constexpr const char* kRosTypeNameKey = "ros_type_name";
// rosbag2's channel metadata: the writers' QoS as a YAML list of profiles.
inline constexpr const char* kOfferedQosProfilesKey = "offered_qos_profiles";

struct ChannelQos {
  Durability durability = Durability::kVolatile;
  Reliability reliability = Reliability::kReliable;
  History history = History::kKeepLast;
  std::uint32_t depth = 1;

  bool operator==(const ChannelQos& other) const;
};

// Adds the four QoS keys to `metadata`, replacing existing values.
void write_qos(const ChannelQos& qos, KeyValueMap& metadata);
// Returns nullopt when no QoS key is present (a file from another recorder). Without our keys it
// reads the first profile of rosbag2's `offered_qos_profiles` (rmw numbers as Humble writes them,
// or Jazzy's words). Throws std::invalid_argument naming the key and value when a present key has
// a bad value.
std::optional<ChannelQos> read_qos(const KeyValueMap& metadata);

// "std_msgs/msg/Header" -> "std_msgs::msg::Header": the name an omgidl Schema record must carry,
// because omgidl decoders (Foxglove) look the schema name up as the root type's scoped name.
std::string ros_name_to_idl_scoped(const std::string& ros_name);

}  // namespace usv::bag
