// Transports and discovery peers from the environment (usv/dds/transport.hpp): what each
// setting does to a participant's QoS, its errors, and two real participants that find each
// other through a static peer alone.
#include "usv/dds/transport.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <map>
#include <memory>
#include <optional>

#include "support/test_domain.hpp"
#include "usv/dds/node.hpp"
#include "usv/dds/qos.hpp"
#include "usv_msgs/msg/MoveCommandPubSubTypes.h"

using eprosima::fastdds::dds::DomainParticipantQos;
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::rtps::IPLocator;
using namespace std::chrono_literals;

namespace {

using Vars = std::map<std::string, std::string>;

// Sets the variables for one test and restores them after it.
class Environment {
 public:
  explicit Environment(const std::map<std::string, std::string>& vars) {
    for (const auto& name :
         {"FASTDDS_BUILTIN_TRANSPORTS", "ROS_STATIC_PEERS", "ROS_AUTOMATIC_DISCOVERY_RANGE",
          "USV_RESPAWN_COUNT"}) {
      const char* v = std::getenv(name);
      saved_[name] = v ? std::optional<std::string>(v) : std::nullopt;
      unsetenv(name);
    }
    for (const auto& [k, v] : vars) setenv(k.c_str(), v.c_str(), 1);
  }
  ~Environment() {
    for (const auto& [k, v] : saved_) v ? setenv(k.c_str(), v->c_str(), 1) : unsetenv(k.c_str());
  }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

template <class D>
int count(const DomainParticipantQos& qos) {
  int n = 0;
  for (const auto& d : qos.transport().user_transports)
    n += std::dynamic_pointer_cast<D>(d) != nullptr;
  return n;
}

std::vector<std::string> peers(const DomainParticipantQos& qos) {
  std::vector<std::string> out;
  for (const auto& l : qos.wire_protocol().builtin.initialPeersList) {
    out.push_back(IPLocator::ip_to_string(l) + ":" + std::to_string(l.port));
  }
  return out;
}

std::string error_of(const std::map<std::string, std::string>& vars) {
  Environment env(vars);
  try {
    usv::dds::transport_settings_from_environment();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(TransportEnvironment, UnsetLeavesTheParticipantAsFastDdsBuildsIt) {
  Environment env(Vars{});
  DomainParticipantQos qos = eprosima::fastdds::dds::PARTICIPANT_QOS_DEFAULT;
  usv::dds::apply_transport_environment(qos);
  EXPECT_TRUE(qos == eprosima::fastdds::dds::PARTICIPANT_QOS_DEFAULT);
}

TEST(TransportEnvironment, UdpV4ReplacesTheBuiltinTransportsWithUdpAlone) {
  Environment env(Vars{{"FASTDDS_BUILTIN_TRANSPORTS", "UDPv4"}});
  const DomainParticipantQos qos = usv::dds::participant_qos("planner");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_EQ(count<UDPv4TransportDescriptor>(qos), 1);
  EXPECT_EQ(count<SharedMemTransportDescriptor>(qos), 0);
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());
}

TEST(TransportEnvironment, ARespawnedNodeRunsOnUdpAloneUnlessTheTransportsAreSet) {
  {
    Environment env(Vars{{"USV_RESPAWN_COUNT", "1"}});
    const DomainParticipantQos qos = usv::dds::participant_qos("planner");
    EXPECT_FALSE(qos.transport().use_builtin_transports);
    EXPECT_EQ(count<UDPv4TransportDescriptor>(qos), 1);
    EXPECT_EQ(count<SharedMemTransportDescriptor>(qos), 0);
  }
  {  // the first run of a node with respawn: true
    Environment env(Vars{{"USV_RESPAWN_COUNT", "0"}});
    EXPECT_EQ(usv::dds::transport_settings_from_environment().transports,
              usv::dds::BuiltinTransports::kDefault);
  }
  {  // an explicit choice wins
    Environment env(Vars{{"USV_RESPAWN_COUNT", "2"}, {"FASTDDS_BUILTIN_TRANSPORTS", "DEFAULT"}});
    EXPECT_EQ(usv::dds::transport_settings_from_environment().transports,
              usv::dds::BuiltinTransports::kDefault);
  }
}

TEST(TransportEnvironment, UdpV4DropsSharedMemoryFromAParticipantWithTransportsOfItsOwn) {
  Environment env(Vars{{"FASTDDS_BUILTIN_TRANSPORTS", "UDPv4"}});
  DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  udp->receiveBufferSize = 12345;
  qos.transport().user_transports = {std::make_shared<SharedMemTransportDescriptor>(), udp};
  usv::dds::apply_transport_environment(qos);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  EXPECT_EQ(qos.transport().user_transports[0], udp);  // its own settings stay
  EXPECT_EQ(udp->receiveBufferSize, 12345u);
}

TEST(TransportEnvironment, StaticPeersAreAnnouncedToBesideTheMulticastGroup) {
  Environment env(Vars{{"ROS_STATIC_PEERS", "10.1.2.3; 10.1.2.4;"}});
  const DomainParticipantQos qos = usv::dds::participant_qos("planner");
  EXPECT_EQ(peers(qos), (std::vector<std::string>{"10.1.2.3:0", "10.1.2.4:0", "239.255.0.1:0"}));
  // Shared memory stays, and each peer is tried on the ports of 32 participant ids.
  EXPECT_EQ(count<SharedMemTransportDescriptor>(qos), 1);
  ASSERT_EQ(count<UDPv4TransportDescriptor>(qos), 1);
  for (const auto& d : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<UDPv4TransportDescriptor>(d)) {
      EXPECT_EQ(d->maxInitialPeersRange, usv::dds::kPeerParticipantIds);
    }
  }
}

TEST(TransportEnvironment, RangeOffAnnouncesToTheStaticPeersOnly) {
  Environment env(Vars{{"ROS_STATIC_PEERS", "10.1.2.3"}, {"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}});
  EXPECT_EQ(peers(usv::dds::participant_qos("planner")), (std::vector<std::string>{"10.1.2.3:0"}));
}

TEST(TransportEnvironment, RangeLocalhostAnnouncesToThisHostAndTheStaticPeers) {
  Environment env(
      Vars{{"ROS_STATIC_PEERS", "10.1.2.3"}, {"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"}});
  EXPECT_EQ(peers(usv::dds::participant_qos("planner")),
            (std::vector<std::string>{"10.1.2.3:0", "127.0.0.1:0"}));
}

TEST(TransportEnvironment, BadValuesNameTheVariableTheValueAndWhatIsExpected) {
  EXPECT_EQ(error_of(Vars{{"FASTDDS_BUILTIN_TRANSPORTS", "udp"}}),
            "FASTDDS_BUILTIN_TRANSPORTS: expected DEFAULT or UDPv4, got \"udp\"");
  EXPECT_EQ(error_of(Vars{{"ROS_AUTOMATIC_DISCOVERY_RANGE", "LAN"}}),
            "ROS_AUTOMATIC_DISCOVERY_RANGE: expected SUBNET, LOCALHOST, OFF or SYSTEM_DEFAULT, got "
            "\"LAN\"");
  EXPECT_NE(
      error_of(Vars{{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}}).find("set ROS_STATIC_PEERS too"),
      std::string::npos);
  EXPECT_EQ(error_of(Vars{{"FASTDDS_BUILTIN_TRANSPORTS", "DEFAULT"},
                          {"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"}}),
            "no error");
}

// Real participants over UDP only, announcing to a static peer and not to the multicast
// group: they find each other through 127.0.0.1, and not through a peer where nobody is.
TEST(TransportEnvironment, ParticipantsFindEachOtherThroughAStaticPeerAlone) {
  auto matched_within = [](const std::string& peer, std::chrono::milliseconds timeout) {
    Environment env(Vars{{"FASTDDS_BUILTIN_TRANSPORTS", "UDPv4"},
                         {"ROS_STATIC_PEERS", peer},
                         {"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}});
    const int domain = usv::testing::claim_domain(0);
    usv::dds::DdsNode pub("pub", domain), sub("sub", domain);
    auto writer = pub.make_writer<usv_msgs::msg::MoveCommandPubSubType>(
        "rt/usv_test/transport", usv::dds::profiles::kLockstepWriter);
    // Only there to be matched.
    [[maybe_unused]] auto reader = sub.make_reader<usv_msgs::msg::MoveCommandPubSubType>(
        "rt/usv_test/transport", usv::dds::profiles::kLockstepReader);
    return pub.wait_for_matches([&] { return writer.matched() > 0; }, timeout);
  };
  EXPECT_TRUE(matched_within("127.0.0.1", 10s));
  EXPECT_FALSE(matched_within("192.0.2.1", 2s));  // TEST-NET-1: nobody answers there
}
