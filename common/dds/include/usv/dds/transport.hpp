#pragma once
// Transports and discovery peers of every participant, from the environment, so a graph
// spread over several hosts is a setting and not a code edit. The variable names are those
// ROS 2 and later Fast DDS releases read, so a ROS 2 user's shell works unchanged:
//   FASTDDS_BUILTIN_TRANSPORTS  DEFAULT (shared memory and UDPv4), UDPv4 (no shared memory),
//                               SHM (this host only)
//   ROS_STATIC_PEERS            "10.0.0.2;10.0.0.3": unicast discovery peers (IPv4 addresses)
//   ROS_AUTOMATIC_DISCOVERY_RANGE  SUBNET (multicast, the default), LOCALHOST (this host and
//                               the static peers), OFF (the static peers only), SYSTEM_DEFAULT
//                               (Fast DDS's own initial peers, untouched)
// ROS_DISCOVERY_SERVER is read by Fast DDS 2.9 itself (README "Several hosts").
// A node the launcher restarted (USV_RESPAWN_COUNT set and not 0) runs on UDPv4 alone unless
// FASTDDS_BUILTIN_TRANSPORTS says otherwise: shared memory cannot reach a node that reopens
// a crashed node's port in Fast DDS 2.9 (transport.cpp says why).
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace usv::dds {

enum class BuiltinTransports { kDefault, kUdpV4, kShm };
enum class DiscoveryRange { kSystemDefault, kSubnet, kLocalhost, kOff };

struct TransportSettings {
  BuiltinTransports transports = BuiltinTransports::kDefault;
  DiscoveryRange range = DiscoveryRange::kSubnet;
  std::vector<std::string> static_peers;  // IPv4 addresses, dotted quads
};

// Ports Fast DDS tries on each static peer: participant ids 0..kPeerParticipantIds-1 (its
// default, 4, is fewer than the nodes, a recorder and a tool on one host).
constexpr unsigned kPeerParticipantIds = 32;

// Reads the three variables; unset or empty ones keep the defaults. Throws
// std::invalid_argument naming the variable, its value and what was expected.
TransportSettings transport_settings_from_environment();

// The settings onto `qos`: the builtin transports replaced by the chosen ones (or, on a
// participant with transports of its own, those of the other kind removed), and the initial
// peers set as the range and static peers say. The defaults leave `qos` as it was.
void apply_transport_settings(const TransportSettings& settings,
                              eprosima::fastdds::dds::DomainParticipantQos& qos);

// apply_transport_settings(transport_settings_from_environment(), qos): what every
// participant of the project calls (participant_qos, the recorder, the player).
void apply_transport_environment(eprosima::fastdds::dds::DomainParticipantQos& qos);

// What every participant of the project calls just before it is created on `domain_id`:
// removes what killed participants left in /dev/shm (stale_shared_memory.hpp) and, when a
// killed participant's port of this domain is still mapped by a live one, takes shared
// memory out of `qos` (UDPv4 stays), so this participant cannot reopen that port and hear
// nothing. Returns the port it kept away from, or 0.
int keep_off_zombie_ports(int domain_id, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace usv::dds
