#include "usv/dds/transport.hpp"

#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netdb.h>

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <stdexcept>

#include "usv/dds/stale_shared_memory.hpp"

namespace usv::dds {

namespace {

using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::TransportDescriptorInterface;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

// RTPS's default discovery multicast group; Fast DDS announces there when it has no peers.
constexpr const char* kDiscoveryMulticast = "239.255.0.1";

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// USV_RESPAWN_COUNT, which the launcher sets to 1, 2, ... in a node it restarted.
bool respawned() {
  const std::string v = env("USV_RESPAWN_COUNT");
  return !v.empty() && v != "0";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A dotted quad as it is, a host name through the resolver (the first IPv4 address).
std::string resolve_ipv4(const std::string& host) {
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) == 1) return host;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || !found) {
    throw std::invalid_argument("ROS_STATIC_PEERS: \"" + host +
                                "\" is neither an IPv4 address nor a host name with one");
  }
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr, text, sizeof text);
  freeaddrinfo(found);
  return text;
}

Locator_t peer(const std::string& ipv4) {
  Locator_t l;  // UDPv4; port 0: Fast DDS tries each participant id's discovery port
  IPLocator::setIPv4(l, ipv4);
  l.port = 0;
  return l;
}

template <class Descriptor>
bool is(const std::shared_ptr<TransportDescriptorInterface>& d) {
  return std::dynamic_pointer_cast<Descriptor>(d) != nullptr;
}

}  // namespace

TransportSettings transport_settings_from_environment() {
  TransportSettings s;
  if (const std::string v = env("FASTDDS_BUILTIN_TRANSPORTS"); v == "UDPv4") {
    s.transports = BuiltinTransports::kUdpV4;
  } else if (!v.empty() && v != "DEFAULT") {
    throw std::invalid_argument("FASTDDS_BUILTIN_TRANSPORTS: expected DEFAULT or UDPv4, got \"" +
                                v + "\"");
  } else if (v.empty() && respawned()) {
    // A node the launcher restarted after a crash stays off shared memory. Its dead
    // predecessor's shared-memory port is a zombie, and the restarted node, taking the same
    // participant id, would open that port again: Fast DDS 2.9 then recreates the port
    // while the live nodes keep writing into the old one, so nothing reaches the new node
    // (eProsima/Fast-DDS#4728, fixed after 2.9). Over UDP it gets everything, and its id's
    // UDP port keeps any later participant off the zombie port too.
    s.transports = BuiltinTransports::kUdpV4;
  }
  if (const std::string v = env("ROS_AUTOMATIC_DISCOVERY_RANGE"); v == "LOCALHOST") {
    s.range = DiscoveryRange::kLocalhost;
  } else if (v == "OFF") {
    s.range = DiscoveryRange::kOff;
  } else if (v == "SYSTEM_DEFAULT") {
    s.range = DiscoveryRange::kSystemDefault;
  } else if (!v.empty() && v != "SUBNET") {
    throw std::invalid_argument(
        "ROS_AUTOMATIC_DISCOVERY_RANGE: expected SUBNET, LOCALHOST, OFF or SYSTEM_DEFAULT, got \"" +
        v + "\"");
  }
  const std::string peers = env("ROS_STATIC_PEERS");
  for (std::size_t from = 0; from <= peers.size();) {
    const std::size_t to = std::min(peers.find(';', from), peers.size());
    if (const std::string host = trim(peers.substr(from, to - from)); !host.empty()) {
      s.static_peers.push_back(resolve_ipv4(host));
    }
    from = to + 1;
  }
  if (s.range == DiscoveryRange::kOff && s.static_peers.empty()) {
    throw std::invalid_argument(
        "ROS_AUTOMATIC_DISCOVERY_RANGE=OFF: set ROS_STATIC_PEERS too (\"host;host\"), or no "
        "participant of the graph can find another");
  }
  return s;
}

void apply_transport_settings(const TransportSettings& s,
                              eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const bool sets_peers = s.range == DiscoveryRange::kLocalhost ||
                          s.range == DiscoveryRange::kOff ||
                          (s.range == DiscoveryRange::kSubnet && !s.static_peers.empty());
  if (s.transports == BuiltinTransports::kDefault && !sets_peers) return;

  // Unicast peers need a UDP descriptor of our own: the builtin one tries only 4 participant
  // ids on each peer.
  auto& t = qos.transport();
  const bool shm = s.transports == BuiltinTransports::kDefault;
  if (t.use_builtin_transports) {
    t.use_builtin_transports = false;
    if (shm) t.user_transports.push_back(std::make_shared<SharedMemTransportDescriptor>());
    t.user_transports.push_back(std::make_shared<UDPv4TransportDescriptor>());
  } else if (!shm) {
    auto& u = t.user_transports;
    u.erase(std::remove_if(u.begin(), u.end(), is<SharedMemTransportDescriptor>), u.end());
    if (std::none_of(u.begin(), u.end(), is<UDPv4TransportDescriptor>)) {
      u.push_back(std::make_shared<UDPv4TransportDescriptor>());
    }
  }
  for (auto& d : t.user_transports) {
    if (is<UDPv4TransportDescriptor>(d))
      d->maxInitialPeersRange = std::max(d->maxInitialPeersRange, kPeerParticipantIds);
  }
  if (!sets_peers) return;

  auto& list = qos.wire_protocol().builtin.initialPeersList;
  list.clear();
  for (const auto& p : s.static_peers) list.push_back(peer(p));
  if (s.range == DiscoveryRange::kSubnet) list.push_back(peer(kDiscoveryMulticast));
  if (s.range == DiscoveryRange::kLocalhost) list.push_back(peer("127.0.0.1"));
}

void apply_transport_environment(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  apply_transport_settings(transport_settings_from_environment(), qos);
}

int keep_off_zombie_ports(int domain_id, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  remove_stale_shared_memory();
  const ZombiePorts zombies = clean_zombie_ports();
  const auto mine = std::find_if(zombies.still_mapped.begin(), zombies.still_mapped.end(),
                                 [&](int port) { return is_port_of_domain(port, domain_id); });
  if (mine == zombies.still_mapped.end()) return 0;
  const auto& t = qos.transport();
  const bool shared_memory =
      t.use_builtin_transports || std::any_of(t.user_transports.begin(), t.user_transports.end(),
                                              is<SharedMemTransportDescriptor>);
  if (!shared_memory) return 0;
  TransportSettings udp;
  udp.transports = BuiltinTransports::kUdpV4;
  udp.range = DiscoveryRange::kSystemDefault;  // the peers stay as the environment set them
  apply_transport_settings(udp, qos);
  return *mine;
}

}  // namespace usv::dds
