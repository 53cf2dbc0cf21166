// libFuzzer target for the CDR of every IDL type. The first byte picks the type, the rest is a
// serialized sample (the 4-byte encapsulation header first), as a reader receives it: the bytes
// go through the recorder's pass-through type (what `usv bag play` republishes) into the typed
// PubSubType that the nodes register (dds::CheckedType). Decoding must succeed or return false;
// a sample that decodes must serialize again, and that encoding must decode and re-encode to
// the same bytes. An exception or a crash is a finding.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "geometry_msgs/msg/PointPubSubTypes.h"
#include "geometry_msgs/msg/PosePubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/QuaternionPubSubTypes.h"
#include "nav_msgs/msg/MapMetaDataPubSubTypes.h"
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "rcl_interfaces/msg/LogPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/NavSatFixPubSubTypes.h"
#include "sensor_msgs/msg/NavSatStatusPubSubTypes.h"
#include "std_msgs/msg/HeaderPubSubTypes.h"
#include "usv/bag/passthrough_type.hpp"
#include "usv/dds/checked_type.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace {

using eprosima::fastdds::dds::TopicDataType;
using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class T>
std::unique_ptr<TopicDataType> make() {
  return std::make_unique<usv::dds::CheckedType<T>>();
}

// The order is the first byte's meaning (fuzz/corpus/fuzz_cdr seeds depend on it).
std::vector<std::unique_ptr<TopicDataType>> make_types() {
  std::vector<std::unique_ptr<TopicDataType>> types;
  types.push_back(make<builtin_interfaces::msg::TimePubSubType>());
  types.push_back(make<rosgraph_msgs::msg::ClockPubSubType>());
  types.push_back(make<std_msgs::msg::HeaderPubSubType>());
  types.push_back(make<geometry_msgs::msg::PointPubSubType>());
  types.push_back(make<geometry_msgs::msg::QuaternionPubSubType>());
  types.push_back(make<geometry_msgs::msg::PosePubSubType>());
  types.push_back(make<geometry_msgs::msg::PoseStampedPubSubType>());
  types.push_back(make<nav_msgs::msg::MapMetaDataPubSubType>());
  types.push_back(make<nav_msgs::msg::OccupancyGridPubSubType>());
  types.push_back(make<nav_msgs::msg::PathPubSubType>());
  types.push_back(make<rcl_interfaces::msg::LogPubSubType>());
  types.push_back(make<sensor_msgs::msg::NavSatStatusPubSubType>());
  types.push_back(make<sensor_msgs::msg::NavSatFixPubSubType>());
  types.push_back(make<usv_msgs::msg::UsvStatePubSubType>());
  types.push_back(make<usv_msgs::msg::RadarScanPubSubType>());
  types.push_back(make<usv_msgs::msg::MoveCommandPubSubType>());
  types.push_back(make<usv_msgs::msg::EpisodeEventPubSubType>());
  return types;
}

std::vector<std::uint8_t> encode(TopicDataType& type, void* sample) {
  SerializedPayload_t payload(type.getSerializedSizeProvider(sample)());
  if (!type.serialize(sample, &payload)) std::abort();
  return {payload.data, payload.data + payload.length};
}

bool decode(TopicDataType& type, const std::vector<std::uint8_t>& bytes, void* sample) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto types = make_types();
  if (size < 1) return 0;
  TopicDataType& type = *types[data[0] % types.size()];

  // As the recorder receives it, then as the player sends it.
  usv::bag::PassthroughType passthrough(type.getName());
  usv::bag::SerializedSample received;
  SerializedPayload_t wire(static_cast<std::uint32_t>(size - 1));
  if (size > 1) std::memcpy(wire.data, data + 1, size - 1);
  wire.length = static_cast<std::uint32_t>(size - 1);
  if (!passthrough.deserialize(&wire, &received)) std::abort();
  SerializedPayload_t replayed(static_cast<std::uint32_t>(received.bytes.size()));
  if (!passthrough.serialize(&received, &replayed)) return 0;  // no encapsulation header
  const std::vector<std::uint8_t> sent(replayed.data, replayed.data + replayed.length);

  void* sample = type.createData();
  if (decode(type, sent, sample)) {
    const std::vector<std::uint8_t> first = encode(type, sample);
    void* again = type.createData();
    if (!decode(type, first, again)) std::abort();
    if (encode(type, again) != first) std::abort();
    type.deleteData(again);
  }
  type.deleteData(sample);
  return 0;
}
