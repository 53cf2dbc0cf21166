#pragma once

// What the three parts of the recorder hand each other: the subscriber describes each topic it
// subscribes to (TopicChannel) and takes samples (RecordedSample); the sample queue carries the
// samples to its file thread; the split writer turns both into channels and messages.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_types.hpp"
#include "usv/bag/schema_encoding.hpp"

namespace usv::bag {

// A topic's handle in the split writer, returned by SplitWriter::add_topic (0, 1, ...).
using TopicId = std::size_t;

// Everything a file needs to declare one topic's channel (and its schema, if we have one).
struct TopicChannel {
  std::string topic;          // DDS name, "rt/usv/chart"
  std::string dds_type_name;  // "usv_msgs::msg::dds_::Chart_"
  std::string ros_type_name;  // "usv_msgs/msg/Chart"
  // The schema text from idl/ in `schema_encoding`, nullopt for a type we have no IDL for
  // (schema id 0).
  std::optional<std::string> schema_text;
  SchemaEncoding schema_encoding = SchemaEncoding::kOmgIdl;
  ChannelQos qos;
};

// One sample as taken: the serialized bytes exactly as the writer sent them.
struct RecordedSample {
  TopicId topic = 0;
  Timestamp log_time = 0;      // when the recorder took it (system clock, ns)
  Timestamp publish_time = 0;  // the writer's source timestamp
  std::vector<std::uint8_t> bytes;
  // A transient-local ("latched") topic's sample: the split writer keeps the last one and
  // writes it again at the start of every later file.
  bool latched = false;
};

}  // namespace usv::bag
