#include "usv/bag/channel_qos.hpp"

#include <stdexcept>

namespace usv::bag {
namespace {

const char* to_word(Durability d) {
  switch (d) {
    case Durability::kVolatile:
      return "volatile";
    case Durability::kTransientLocal:
      return "transient_local";
    case Durability::kTransient:
      return "transient";
    case Durability::kPersistent:
      return "persistent";
  }
  return "volatile";
}

const char* to_word(Reliability r) {
  return r == Reliability::kReliable ? "reliable" : "best_effort";
}

const char* to_word(History h) { return h == History::kKeepAll ? "keep_all" : "keep_last"; }

[[noreturn]] void bad(const char* key, const std::string& value, const char* expected) {
  throw std::invalid_argument(std::string("channel metadata key '") + key + "' has value '" +
                              value + "', expected " + expected);
}

}  // namespace

bool ChannelQos::operator==(const ChannelQos& o) const {
  return durability == o.durability && reliability == o.reliability && history == o.history &&
         depth == o.depth;
}

void write_qos(const ChannelQos& qos, KeyValueMap& metadata) {
  metadata[kQosDurabilityKey] = to_word(qos.durability);
  metadata[kQosReliabilityKey] = to_word(qos.reliability);
  metadata[kQosHistoryKey] = to_word(qos.history);
  metadata[kQosDepthKey] = std::to_string(qos.depth);
}

std::optional<ChannelQos> read_qos(const KeyValueMap& metadata) {
  ChannelQos qos;
  bool any = false;
  if (auto it = metadata.find(kQosDurabilityKey); it != metadata.end()) {
    any = true;
    const std::string& v = it->second;
    if (v == "volatile")
      qos.durability = Durability::kVolatile;
    else if (v == "transient_local")
      qos.durability = Durability::kTransientLocal;
    else if (v == "transient")
      qos.durability = Durability::kTransient;
    else if (v == "persistent")
      qos.durability = Durability::kPersistent;
    else
      bad(kQosDurabilityKey, v, "volatile, transient_local, transient or persistent");
  }
  if (auto it = metadata.find(kQosReliabilityKey); it != metadata.end()) {
    any = true;
    const std::string& v = it->second;
    if (v == "reliable")
      qos.reliability = Reliability::kReliable;
    else if (v == "best_effort")
      qos.reliability = Reliability::kBestEffort;
    else
      bad(kQosReliabilityKey, v, "reliable or best_effort");
  }
  if (auto it = metadata.find(kQosHistoryKey); it != metadata.end()) {
    any = true;
    const std::string& v = it->second;
    if (v == "keep_last")
      qos.history = History::kKeepLast;
    else if (v == "keep_all")
      qos.history = History::kKeepAll;
    else
      bad(kQosHistoryKey, v, "keep_last or keep_all");
  }
  if (auto it = metadata.find(kQosDepthKey); it != metadata.end()) {
    any = true;
    const std::string& v = it->second;
    std::size_t used = 0;
    unsigned long depth = 0;
    try {
      depth = std::stoul(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != v.size() || v.empty() || v[0] == '-' || depth == 0 || depth > 0xFFFFFFFFul) {
      bad(kQosDepthKey, v, "a positive integer");
    }
    qos.depth = static_cast<std::uint32_t>(depth);
  }
  if (!any) return std::nullopt;
  return qos;
}

std::string ros_name_to_idl_scoped(const std::string& ros_name) {
  std::string out;
  for (char c : ros_name) {
    if (c == '/') {
      out += "::";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace usv::bag
