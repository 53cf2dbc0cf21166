#pragma once
// The remote participants a node has heard announce themselves and, when secured, which of
// them it has authenticated: what a node waiting for a peer adds to its "still waiting" report,
// so that a secured pair that never finished its handshake (a Fast DDS 2.9 race, README "Why the
// secured graph stalled") is named by the node it left waiting. Fast DDS calls the listener on
// its discovery threads; report() may be called from any thread.
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace usv::dds {

class PeerWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
#if HAVE_SECURITY
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
#endif

  // "peers 5 announced" or, secured, "peers 5 announced, 4 authenticated; not authenticated:
  // logger (12 s)", naming each peer by its participant name (or GUID prefix); every peer heard
  // since the start counts, those gone since too ("logger (gone)").
  std::string report(bool secured) const;

 private:
  struct Peer {
    std::string name;
    std::chrono::steady_clock::time_point announced;
    bool authenticated = false;
    bool gone = false;  // removed or dropped since: still counted and, unauthenticated, named
  };
  mutable std::mutex mutex_;
  std::map<std::string, Peer> peers_;  // by GUID prefix
};

}  // namespace usv::dds
