#include "usv/bag/passthrough_type.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace usv::bag {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

PassthroughType::PassthroughType(const std::string& type_name, std::uint32_t max_serialized_size) {
  setName(type_name.c_str());
  m_typeSize = max_serialized_size;
  m_isGetKeyDefined = false;
  // There is no TypeObject for a name we only pass through; announcing a made-up one would
  // stop matching with writers that announce the real one.
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool PassthroughType::serialize(void* data, SerializedPayload_t* payload) {
  const auto* sample = static_cast<const SerializedSample*>(data);
  const std::size_t n = sample->bytes.size();
  if (n < 4 || n > payload->max_size) return false;
  std::memcpy(payload->data, sample->bytes.data(), n);
  payload->length = static_cast<std::uint32_t>(n);
  // The payload's encapsulation mirrors the first two header bytes (big-endian on the wire).
  payload->encapsulation = static_cast<std::uint16_t>((sample->bytes[0] << 8) | sample->bytes[1]);
  return true;
}

bool PassthroughType::deserialize(SerializedPayload_t* payload, void* data) {
  auto* sample = static_cast<SerializedSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> PassthroughType::getSerializedSizeProvider(void* data) {
  const auto* sample = static_cast<const SerializedSample*>(data);
  return [sample]() { return static_cast<std::uint32_t>(sample->bytes.size()); };
}

void* PassthroughType::createData() { return new SerializedSample(); }

void PassthroughType::deleteData(void* data) { delete static_cast<SerializedSample*>(data); }

bool PassthroughType::getKey(void*, InstanceHandle_t*, bool) { return false; }

}  // namespace usv::bag
