#include "usv/names/names.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace usv::names {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const NameError& e) {
    return e.what();
  }
  return "";
}

TEST(Names, TheDefaultNamespaceKeepsTodaysTopicNames) {
  const NameResolver r;
  EXPECT_EQ(r.ns(), "/usv");
  EXPECT_EQ(r.resolve("chart"), "/usv/chart");
  EXPECT_EQ(r.dds_topic("chart"), "rt/usv/chart");
  EXPECT_EQ(r.dds_topic("episode"), "rt/usv/episode");
  EXPECT_EQ(r.dds_topic("/rosout"), "rt/rosout");
  EXPECT_EQ(r.logger_name("planner"), "planner");
}

TEST(Names, ANamespacePrefixesRelativeNamesOnly) {
  const NameResolver r("/usv1");
  EXPECT_EQ(r.resolve("cmd"), "/usv1/cmd");
  EXPECT_EQ(r.dds_topic("state"), "rt/usv1/state");
  EXPECT_EQ(r.resolve("/rosout"), "/rosout");
  EXPECT_EQ(r.logger_name("planner"), "usv1.planner");
  EXPECT_EQ(NameResolver("/fleet/usv2").logger_name("sim"), "fleet.usv2.sim");
  EXPECT_EQ(NameResolver("/").resolve("chart"), "/chart");
}

TEST(Names, ARemapSharesOneTopicAcrossNamespaces) {
  const NameResolver r("/usv3", {{"chart", "/usv/chart"}});
  EXPECT_EQ(r.resolve("chart"), "/usv/chart");
  EXPECT_EQ(r.resolve("state"), "/usv3/state");
  // FROM is resolved in the node's namespace too: the absolute form matches the same name.
  EXPECT_EQ(NameResolver("/usv3", {{"/usv3/chart", "map"}}).resolve("chart"), "/usv3/map");
  EXPECT_EQ(NameResolver("/usv3", {{"/usv/chart", "map"}}).resolve("chart"), "/usv3/chart");
}

TEST(Names, RejectsNamespacesThatAreNotRos2Names) {
  EXPECT_EQ(namespace_problem("/usv1"), "");
  EXPECT_EQ(namespace_problem("/"), "");
  EXPECT_EQ(namespace_problem("/a_b/C9"), "");
  EXPECT_EQ(namespace_problem("usv1"), "must start with '/'");
  EXPECT_EQ(namespace_problem(""), "is empty (the root namespace is \"/\")");
  EXPECT_EQ(namespace_problem("/usv//1"), "contains '//' (an empty token)");
  EXPECT_EQ(namespace_problem("/usv1/"), "ends with '/'");
  EXPECT_EQ(namespace_problem("/usv-1"),
            "contains '-' (allowed: A-Z a-z 0-9 _ and / between tokens)");
  EXPECT_EQ(namespace_problem("/1usv"), "has a token that starts with a digit");
  EXPECT_EQ(error_of([] { NameResolver r("usv1"); }),
            "namespace \"usv1\" is not a valid ROS 2 namespace: it must start with '/'");
}

TEST(Names, TakesRosArgsOutOfTheCommandLine) {
  const auto a = take_ros_args({"--seed", "3", "--ros-args", "-r", "__ns:=/usv2", "--remap",
                                "chart:=/usv/chart", "--", "--stats"});
  EXPECT_EQ(a.rest, (std::vector<std::string>{"--seed", "3", "--stats"}));
  ASSERT_TRUE(a.ns);
  EXPECT_EQ(*a.ns, "/usv2");
  EXPECT_EQ(a.remaps, (std::vector<Remap>{{"chart", "/usv/chart"}}));
  const auto none = take_ros_args({"--seed", "3"});
  EXPECT_FALSE(none.ns);
  EXPECT_EQ(none.rest.size(), 2u);
  EXPECT_EQ(make_resolver(std::nullopt, a).resolve("state"), "/usv2/state");
  EXPECT_EQ(make_resolver(std::nullopt, a).resolve("chart"), "/usv/chart");
  EXPECT_EQ(make_resolver("/usv2", a).ns(), "/usv2");
  EXPECT_EQ(make_resolver(std::nullopt, none).ns(), "/usv");
}

TEST(Names, RejectsBadRosArgsNamingTheValue) {
  EXPECT_EQ(error_of([] {
              take_ros_args({"--ros-args", "-r", "__ns:=/usv//2"});
            }),
            "__ns:=/usv//2: \"/usv//2\" is not a valid ROS 2 namespace: it contains '//' (an empty "
            "token)");
  EXPECT_EQ(error_of([] {
              take_ros_args({"--ros-args", "-p", "x:=1"});
            }),
            "--ros-args: \"-p\" is not supported (only -r FROM:=TO and -r __ns:=/NAMESPACE)");
  EXPECT_EQ(error_of([] { take_ros_args({"--ros-args", "-r"}); }), "--ros-args: -r needs FROM:=TO");
  EXPECT_EQ(error_of([] {
              take_ros_args({"--ros-args", "-r", "chart"});
            }),
            "remap \"chart\": expected FROM:=TO (e.g. chart:=/usv/chart)");
  EXPECT_NE(error_of([] {
              take_ros_args({"--ros-args", "-r", "chart:=/a/"});
            }).find("ends with '/'"),
            std::string::npos);
  const auto a = take_ros_args({"--ros-args", "-r", "__ns:=/usv2"});
  EXPECT_EQ(error_of([&] { make_resolver("/usv3", a); }),
            "--namespace /usv3 and --ros-args -r __ns:=/usv2 disagree: give one");
  EXPECT_EQ(error_of([] { make_resolver("usv3", {}); }),
            "--namespace usv3: \"usv3\" is not a valid ROS 2 namespace: it must start with '/'");
}

}  // namespace
}  // namespace usv::names
