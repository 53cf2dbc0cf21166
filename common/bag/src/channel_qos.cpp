#include "usv/bag/channel_qos.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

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

namespace {

// One policy of the first profile in rosbag2's offered_qos_profiles YAML: a number (rmw enum,
// Humble) or a word (Jazzy). 0 is rmw's "system default", which Fast DDS resolves to the
// first choice of each pair below.
int policy_value(const std::string& key, const std::string& v,
                 const std::vector<std::string>& words) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (v == words[i] || v == std::to_string(i)) return static_cast<int>(i);
  }
  throw std::invalid_argument(std::string(kOfferedQosProfilesKey) + ": " + key + " \"" + v +
                              "\": expected one of 0.." + std::to_string(words.size() - 1));
}

std::optional<ChannelQos> qos_from_offered_profiles(const std::string& yaml) {
  ChannelQos qos;
  bool any = false;
  std::istringstream in(yaml);
  std::string line;
  int entries = 0;
  while (std::getline(in, line)) {
    if (line.rfind("- ", 0) == 0 && ++entries > 1) break;  // the first writer's profile only
    std::string text = line.substr(line.rfind("- ", 0) == 0 ? 2 : 0);
    const std::size_t first = text.find_first_not_of(' ');
    if (first != 2 && !(first == 0 && line.rfind("- ", 0) == 0)) continue;  // nested (sec, nsec)
    text = text.substr(first);
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = text.substr(0, colon);
    std::string value = text.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    if (key == "history") {
      any = true;
      qos.history = policy_value(key, value, {"system_default", "keep_last", "keep_all"}) == 2
                        ? History::kKeepAll
                        : History::kKeepLast;
    } else if (key == "depth") {
      try {
        qos.depth = static_cast<std::uint32_t>(std::max(1ul, std::stoul(value)));
      } catch (const std::exception&) {
        throw std::invalid_argument(std::string(kOfferedQosProfilesKey) + ": depth \"" + value +
                                    "\": expected a non-negative integer");
      }
    } else if (key == "reliability") {
      any = true;
      qos.reliability = policy_value(key, value, {"system_default", "reliable", "best_effort"}) == 2
                            ? Reliability::kBestEffort
                            : Reliability::kReliable;
    } else if (key == "durability") {
      any = true;
      qos.durability =
          policy_value(key, value, {"system_default", "transient_local", "volatile"}) == 1
              ? Durability::kTransientLocal
              : Durability::kVolatile;
    }
  }
  if (!any) return std::nullopt;
  return qos;
}

}  // namespace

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
  if (!any) {
    if (auto it = metadata.find(kOfferedQosProfilesKey); it != metadata.end())
      return qos_from_offered_profiles(it->second);
    return std::nullopt;
  }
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
