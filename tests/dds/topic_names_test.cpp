#include "usv/dds/topic_names.hpp"

#include <gtest/gtest.h>

#include "usv/dds/qos.hpp"
#include "usv/names/names.hpp"

namespace usv::dds {
namespace {

TEST(TopicNames, RosNamesTravelUnderTheRtPrefix) {
  EXPECT_EQ(dds_topic_name("/usv/chart"), "rt/usv/chart");
  EXPECT_EQ(ros_topic_name("rt/usv/chart"), "/usv/chart");
  EXPECT_EQ(ros_topic_name(dds_topic_name("/rosout")), "/rosout");
}

TEST(TopicNames, NamesOutsideTheRosFormPassThrough) {
  EXPECT_EQ(dds_topic_name("rt/usv/chart"), "rt/usv/chart");
  EXPECT_EQ(dds_topic_name("square"), "square");
  EXPECT_EQ(ros_topic_name("/usv/chart"), "/usv/chart");
  EXPECT_EQ(ros_topic_name("square"), "square");
  EXPECT_EQ(dds_topic_name(""), "");
}

// Recordings, tests and ROS 2 clients know the graph's topics by these names: the default
// namespace must give them byte for byte.
TEST(TopicNames, TheDefaultNamespaceGivesTheTopicsOfTheGraphByteForByte) {
  const names::NameResolver r;
  EXPECT_EQ(r.dds_topic(relative_topics::kChart), topics::kChart);
  EXPECT_EQ(r.dds_topic(relative_topics::kGoal), topics::kGoal);
  EXPECT_EQ(r.dds_topic(relative_topics::kState), topics::kState);
  EXPECT_EQ(r.dds_topic(relative_topics::kRadar), topics::kRadar);
  EXPECT_EQ(r.dds_topic(relative_topics::kCmd), topics::kCmd);
  EXPECT_EQ(r.dds_topic(relative_topics::kEpisode), topics::kEpisode);
  EXPECT_EQ(r.dds_topic(relative_topics::kPlan), topics::kPlan);
  EXPECT_EQ(r.dds_topic(relative_topics::kFix), topics::kFix);
  EXPECT_EQ(names::NameResolver("/usv7").dds_topic(relative_topics::kCmd), "rt/usv7/cmd");
}

}  // namespace
}  // namespace usv::dds
