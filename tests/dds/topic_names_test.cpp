#include "usv/dds/topic_names.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace usv::dds
