// The participant profile (config/qos/usv_qos.xml) every participant of the graph takes its
// discovery settings from.
#include "usv/dds/qos.hpp"

#include <gtest/gtest.h>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

// The profile holds what the code used to set by hand on the default QoS.
TEST(ParticipantProfile, IsTheDefaultWithTheGraphsDiscoveryTimes) {
  using eprosima::fastrtps::Duration_t;
  eprosima::fastdds::dds::DomainParticipantQos expected =
      eprosima::fastdds::dds::PARTICIPANT_QOS_DEFAULT;
  expected.name("planner");
  auto& d = expected.wire_protocol().builtin.discovery_config;
  d.initial_announcements.count = 10;
  d.initial_announcements.period = Duration_t(0, 50000000);
  d.leaseDuration_announcementperiod = Duration_t(0, 500000000);
  d.leaseDuration = Duration_t(10, 0);
  EXPECT_TRUE(usv::dds::participant_qos("planner") == expected);
}

TEST(ParticipantProfile, LendsOnlyItsDiscoveryTimesToAParticipantWithSettingsOfItsOwn) {
  eprosima::fastdds::dds::DomainParticipantQos qos =
      eprosima::fastdds::dds::PARTICIPANT_QOS_DEFAULT;
  qos.name("recorder");
  qos.transport().use_builtin_transports = false;
  usv::dds::use_fast_discovery(qos);
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(d.initial_announcements.count, 10u);
  EXPECT_EQ(d.initial_announcements.period, eprosima::fastrtps::Duration_t(0, 50000000));
  EXPECT_EQ(d.leaseDuration_announcementperiod, eprosima::fastrtps::Duration_t(0, 500000000));
  EXPECT_EQ(d.leaseDuration, eprosima::fastrtps::Duration_t(10, 0));
  EXPECT_EQ(qos.name().to_string(), "recorder");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
}
