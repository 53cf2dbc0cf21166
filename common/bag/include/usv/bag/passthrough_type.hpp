#pragma once

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <string>
#include <vector>

namespace usv::bag {

// One DDS sample as it travelled: the serialized payload exactly as the writer produced it,
// the 4-byte encapsulation header (e.g. 00 01 00 00 for XCDR1 little endian) included.
struct SerializedSample {
  std::vector<std::uint8_t> bytes;
};

// A TopicDataType that does not decode: a reader receives each sample's bytes untouched, and a
// writer sends the bytes it is given. Registered under the recorded type name (the
// `dds_type_name` channel metadata), it lets the recorder store exactly what a writer sent and
// the player republish the same bytes that the original subscribers then match and decode.
//
// Unkeyed only (getKey() is not defined): keyed topics would need the key fields decoded.
// No TypeObject/TypeInformation is announced, so matching is by topic and type name, as for
// our fastddsgen types (generated without -typeobject).
class PassthroughType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `max_serialized_size` sizes the preallocated payloads; larger samples still pass, as the
  // default memory policy reallocates.
  explicit PassthroughType(const std::string& type_name,
                           std::uint32_t max_serialized_size = 64 * 1024);

  // Copies `data` (a SerializedSample*) into the payload. Fails for fewer than 4 bytes (no
  // encapsulation header) or a payload too small.
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override;
};

}  // namespace usv::bag
