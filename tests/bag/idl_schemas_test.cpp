// The omgidl schema texts the recorder writes, built from idl/.
#include "usv/bag/idl_schemas.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

// ---- ros2msg: the .msg texts converted from idl/ ----

using usv::bag::idl_type_names;
using usv::bag::ros2msg_schema_text;
using usv::bag::ros2msg_text;

namespace {

// The field lines of a .msg text: comments, constants and blank lines removed.
std::string fields_of(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.empty() || line.find('=') != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

}  // namespace

// The standard messages as ROS 2 (Humble) defines them, field for field: the IDL in idl/ must
// give exactly these, or ROS 2 tools would decode our bytes with another layout.
TEST(Ros2MsgSchemas, StandardMessagesMatchTheRos2DefinitionsFieldForField) {
  const std::map<std::string, std::string> ros2 = {
      {"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/msg/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/msg/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"},
      {"geometry_msgs/msg/Pose",
       "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"},
      {"geometry_msgs/msg/PoseStamped", "std_msgs/Header header\ngeometry_msgs/Pose pose\n"},
      {"nav_msgs/msg/MapMetaData",
       "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\n"
       "geometry_msgs/Pose origin\n"},
      {"nav_msgs/msg/OccupancyGrid",
       "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n"},
      {"nav_msgs/msg/Path", "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n"},
      {"rosgraph_msgs/msg/Clock", "builtin_interfaces/Time clock\n"},
      {"rcl_interfaces/msg/Log",
       "builtin_interfaces/Time stamp\nuint8 level\nstring name\nstring msg\nstring file\n"
       "string function\nuint32 line\n"},
      {"sensor_msgs/msg/NavSatStatus", "int8 status\nuint16 service\n"},
      {"sensor_msgs/msg/NavSatFix",
       "std_msgs/Header header\nsensor_msgs/NavSatStatus status\nfloat64 latitude\n"
       "float64 longitude\nfloat64 altitude\nfloat64[9] position_covariance\n"
       "uint8 position_covariance_type\n"},
  };
  for (const auto& [name, expected] : ros2) {
    const auto text = ros2msg_text(name);
    ASSERT_TRUE(text.has_value()) << name;
    EXPECT_EQ(fields_of(*text), expected) << name;
  }
}

TEST(Ros2MsgSchemas, ConstantsComeFirstAndCommentsStay) {
  const auto text = ros2msg_text("sensor_msgs/msg/NavSatStatus");
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text,
            "int8 STATUS_NO_FIX=-1\nint8 STATUS_FIX=0\nint8 STATUS_SBAS_FIX=1\n"
            "int8 STATUS_GBAS_FIX=2\nuint16 SERVICE_GPS=1\nuint16 SERVICE_GLONASS=2\n"
            "uint16 SERVICE_COMPASS=4\nuint16 SERVICE_GALILEO=8\n\nint8 status\nuint16 service\n");
  const auto state = ros2msg_text("usv_msgs/msg/UsvState");
  ASSERT_TRUE(state.has_value());
  EXPECT_NE(state->find("int32 cell_x  # column from the chart's west edge\n"), std::string::npos);
}

// rosbag2's MessageDefinitionCache order: the root, then each dependency depth first, a type's
// dependencies in name order, each once, after an 80-'=' line and "MSG: pkg/Type".
TEST(Ros2MsgSchemas, ConcatenatesDependenciesAsRosbag2Does) {
  const std::string sep = "\n" + std::string(80, '=') + "\nMSG: ";
  const auto text = ros2msg_schema_text("nav_msgs/msg/OccupancyGrid");
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text,
            "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n" + sep +
                "nav_msgs/MapMetaData\nbuiltin_interfaces/Time map_load_time\n"
                "float32 resolution\nuint32 width\nuint32 height\ngeometry_msgs/Pose origin\n" +
                sep + "builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n" + sep +
                "geometry_msgs/Pose\ngeometry_msgs/Point position\n"
                "geometry_msgs/Quaternion orientation\n" +
                sep + "geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n" + sep +
                "geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w\n" + sep +
                "std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n");
}

// Every type a recording can carry decodes from its schema alone: each non-primitive field type
// of every section has a section of its own.
TEST(Ros2MsgSchemas, EveryIdlTypeHasItsFullDependencyClosure) {
  const std::set<std::string> primitives = {"bool",   "byte",  "char",   "float32", "float64",
                                            "int8",   "uint8", "int16",  "uint16",  "int32",
                                            "uint32", "int64", "uint64", "string",  "wstring"};
  const std::vector<std::string> names = idl_type_names();
  EXPECT_GE(names.size(), 17u);
  for (const std::string& name : names) {
    const auto text = ros2msg_schema_text(name);
    ASSERT_TRUE(text.has_value()) << name;
    std::set<std::string> defined = {name.substr(0, name.find('/')) + name.substr(name.rfind('/'))};
    std::set<std::string> used;
    std::istringstream in(*text);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("MSG: ", 0) == 0) {
        EXPECT_TRUE(defined.insert(line.substr(5)).second) << name << ": twice: " << line;
        continue;
      }
      const std::string f = fields_of(line);
      if (f.empty() || line[0] == '=') continue;
      std::string type = f.substr(0, f.find(' '));
      type = type.substr(0, type.find('['));
      if (!primitives.count(type)) used.insert(type);
    }
    for (const std::string& u : used) EXPECT_TRUE(defined.count(u)) << name << " uses " << u;
  }
}

TEST(Ros2MsgSchemas, UnknownTypesHaveNoSchema) {
  EXPECT_FALSE(ros2msg_schema_text("bench/Blob").has_value());
  EXPECT_FALSE(ros2msg_text("usv_msgs/msg/Nope").has_value());
}
