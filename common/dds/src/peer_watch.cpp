#include "usv/dds/peer_watch.hpp"

#include <sstream>

namespace usv::dds {

namespace {

std::string prefix_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::ostringstream s;
  s << prefix;
  return s.str();
}

}  // namespace

void PeerWatch::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                         eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const std::string key = prefix_of(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT: {
      Peer& p = peers_[key];
      p.name = info.info.m_participantName.to_string();
      p.gone = false;
      if (p.announced == std::chrono::steady_clock::time_point{})
        p.announced = std::chrono::steady_clock::now();
      break;
    }
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      // Kept: a recorder's summary, made after the graph has left, still says who it heard and
      // whether each one authenticated while it was there.
      if (auto it = peers_.find(key); it != peers_.end()) it->second.gone = true;
      break;
    default:
      break;
  }
}

#if HAVE_SECURITY
void PeerWatch::onParticipantAuthentication(
    eprosima::fastdds::dds::DomainParticipant*,
    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status != eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  // Authentication can be reported before the discovery callback of the same peer.
  Peer& p = peers_[prefix_of(info.guid.guidPrefix)];
  p.authenticated = true;
  if (p.announced == std::chrono::steady_clock::time_point{})
    p.announced = std::chrono::steady_clock::now();
}
#endif

std::string PeerWatch::report(bool secured) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::ostringstream out;
  out << "peers " << peers_.size() << " announced";
  if (!secured) return out.str();
  int authenticated = 0;
  std::string missing;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [prefix, p] : peers_) {
    if (p.authenticated) {
      ++authenticated;
      continue;
    }
    const auto waited = std::chrono::duration_cast<std::chrono::seconds>(now - p.announced).count();
    missing += (missing.empty() ? "" : ", ") + (p.name.empty() ? prefix : p.name) + " (" +
               (p.gone ? std::string("gone") : std::to_string(waited) + " s") + ")";
  }
  out << ", " << authenticated << " authenticated";
  if (!missing.empty()) out << "; not authenticated: " << missing;
  return out.str();
}

}  // namespace usv::dds
