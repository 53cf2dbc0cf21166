// The omgidl schema texts the recorder writes, built from idl/.
#include "usv/bag/idl_schemas.hpp"

#include <gtest/gtest.h>

using usv::bag::omgidl_schema_text;
using usv::bag::ros_name_from_dds_type;

TEST(IdlSchemas, UnmanglesRos2DdsTypeNames) {
  EXPECT_EQ(ros_name_from_dds_type("usv_msgs::msg::dds_::UsvState_"), "usv_msgs/msg/UsvState");
  EXPECT_EQ(ros_name_from_dds_type("std_msgs::msg::dds_::Header_"), "std_msgs/msg/Header");
  EXPECT_EQ(ros_name_from_dds_type("bench::Blob"), "bench/Blob");
}

TEST(IdlSchemas, ConcatenatesDependenciesFirstWithoutIncludesGuardsOrComments) {
  const auto text = omgidl_schema_text("geometry_msgs/msg/PoseStamped");
  ASSERT_TRUE(text.has_value());
  const auto time = text->find("struct Time");
  const auto header = text->find("struct Header");
  const auto pose = text->find("struct Pose {");
  const auto stamped = text->find("struct PoseStamped");
  ASSERT_NE(time, std::string::npos);
  EXPECT_LT(time, header);
  EXPECT_LT(header, stamped);
  EXPECT_LT(pose, stamped);
  EXPECT_EQ(text->find("#include"), std::string::npos);
  EXPECT_EQ(text->find("#ifndef"), std::string::npos);
  EXPECT_EQ(text->find("//"), std::string::npos);
  // Each type once, even when reached twice (Header via PoseStamped only; Time via Header).
  EXPECT_EQ(text->find("struct Time", time + 1), std::string::npos);
}

TEST(IdlSchemas, UnknownTypesHaveNoSchema) {
  EXPECT_FALSE(omgidl_schema_text("bench/Blob").has_value());
  EXPECT_FALSE(omgidl_schema_text("usv_msgs/msg/Nope").has_value());
}
