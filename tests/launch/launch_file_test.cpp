#include "usv/launch/launch_file.hpp"

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "usv/config/config_node.hpp"

using namespace usv;

namespace {
launch::SubstitutionContext ctx() {
  launch::SubstitutionContext c;
  c.share_dir = "/share";
  c.bin_dir = "/bin";
  c.out_dir = "/out";
  c.domain_id = 7;
  return c;
}
std::string error_of(const std::filesystem::path& p, launch::SubstitutionContext c = ctx()) {
  try {
    launch::load_launch_file(p, c);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LaunchFile, SubstitutesArgumentsAndFolders) {
  usv::testing::TempDir dir;
  const auto f = dir.write("l.yaml",
                           "arguments:\n  n: {default: \"5\"}\nnodes:\n"
                           "  - {name: a, executable: x, args: [\"$(arg n)\", \"$(out)/f\", "
                           "\"$(share)\", \"$(domain)\"]}\n");
  auto c = ctx();
  auto d = launch::load_launch_file(f, c);
  ASSERT_EQ(d.nodes.size(), 1u);
  EXPECT_EQ(d.nodes[0].args, (std::vector<std::string>{"5", "/out/f", "/share", "7"}));
  EXPECT_TRUE(d.nodes[0].required);
  c.argument_overrides["n"] = "9";
  d = launch::load_launch_file(f, c);
  EXPECT_EQ(d.nodes[0].args[0], "9");
}

TEST(LaunchFile, RejectsAnUndeclaredArgumentOverride) {
  usv::testing::TempDir dir;
  const auto f = dir.write("l.yaml", "nodes:\n  - {name: a, executable: x}\n");
  auto c = ctx();
  c.argument_overrides["planer"] = "x";
  EXPECT_NE(error_of(f, c).find("planer:=x: no such argument"), std::string::npos)
      << error_of(f, c);
}

TEST(LaunchFile, RejectsAnUnknownSubstitution) {
  usv::testing::TempDir dir;
  const auto f = dir.write("l.yaml", "nodes:\n  - {name: a, executable: \"$(pkg x)\"}\n");
  EXPECT_NE(error_of(f).find("unknown substitution $(pkg x)"), std::string::npos) << error_of(f);
}

TEST(LaunchFile, RejectsMalformedFiles) {
  usv::testing::TempDir dir;
  EXPECT_NE(error_of(dir.write("a.yaml", "- 1\n")).find("must be a mapping"), std::string::npos);
  EXPECT_NE(error_of(dir.write("b.yaml", "nodes: []\n")).find("at least one node"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("c.yaml", "nodes:\n  - {executable: x}\n")).find("name: missing"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("d.yaml", "nodes:\n  - {name: a, executable: x, requird: true}\n"))
                .find("requird: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(dir.write("e.yaml",
                         "nodes:\n  - {name: a, executable: x}\n  - {name: a, executable: y}\n"))
          .find("two nodes are named"),
      std::string::npos);
  EXPECT_NE(error_of(dir.write("f.yaml", "nodes: [unclosed\n")).find("not valid YAML"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("g.yaml", "nodes:\n  - {name: a, executable: x, args: 3}\n"))
                .find("args: expected a list"),
            std::string::npos);
}

TEST(LaunchFile, NamesTheNodeWhoseExecutableIsMissing) {
  usv::testing::TempDir dir;
  auto d = launch::load_launch_file(
      dir.write("l.yaml", "nodes:\n  - {name: sim, executable: no_such_node_binary}\n"), ctx());
  try {
    launch::resolve_executables(d, dir.path().string());
    FAIL();
  } catch (const launch::LaunchError& e) {
    EXPECT_NE(std::string(e.what()).find("node sim: executable \"no_such_node_binary\" not found"),
              std::string::npos)
        << e.what();
  }
}

// Found after fuzz_chart's finding, by looking for the same call: an executable name longer
// than NAME_MAX (255 bytes) made std::filesystem::is_regular_file throw filesystem_error, which
// named neither the launch file nor the node. Both lookups (bin_dir, then PATH) must say
// "not found" instead.
TEST(LaunchFile, AnExecutableNameTooLongForTheFileSystemIsNotFoundNamingTheNode) {
  usv::testing::TempDir dir;
  const std::string name(300, 'x');
  for (const std::string& executable : {name, dir.path().string() + "/" + name}) {
    auto d = launch::load_launch_file(
        dir.write("l.yaml", "nodes:\n  - {name: sim, executable: " + executable + "}\n"), ctx());
    try {
      launch::resolve_executables(d, dir.path().string());
      FAIL() << "resolved an executable of " << executable.size() << " bytes";
    } catch (const launch::LaunchError& e) {
      EXPECT_NE(std::string(e.what()).find("node sim: executable \"" + executable + "\" not found"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(LaunchFile, ReadsRespawnAndItsDelayInSeconds) {
  usv::testing::TempDir dir;
  const auto d = launch::load_launch_file(
      dir.write("l.yaml",
                "nodes:\n  - {name: a, executable: x, respawn: true, respawn_delay: 0.25}\n"
                "  - {name: b, executable: x, respawn: true}\n  - {name: c, executable: x}\n"),
      ctx());
  ASSERT_EQ(d.nodes.size(), 3u);
  EXPECT_TRUE(d.nodes[0].respawn);
  EXPECT_EQ(d.nodes[0].respawn_delay, std::chrono::milliseconds(250));
  EXPECT_TRUE(d.nodes[1].respawn);
  EXPECT_EQ(d.nodes[1].respawn_delay, std::chrono::milliseconds(0));
  EXPECT_FALSE(d.nodes[2].respawn);
}

TEST(LaunchFile, RejectsBadRespawnValuesNamingTheFileAndKey) {
  usv::testing::TempDir dir;
  const auto expect_error = [&](const std::string& node, const std::string& wanted) {
    const auto f = dir.write("bad.yaml", "nodes:\n  - {name: a, executable: x, " + node + "}\n");
    const std::string e = error_of(f);
    EXPECT_NE(e.find(f.string()), std::string::npos) << e;
    EXPECT_NE(e.find(wanted), std::string::npos) << node << " -> " << e;
  };
  expect_error("respawn: maybe", "respawn: expected a boolean");
  expect_error("respawn: true, respawn_delay: soon", "respawn_delay: expected a number");
  expect_error("respawn: true, respawn_delay: -1",
               "respawn_delay: expected seconds in 0..3600, got \"-1\"");
  expect_error("respawn: true, respawn_delay: 5000",
               "respawn_delay: expected seconds in 0..3600, got \"5000\"");
  expect_error("respawn: true, respawn_delay: .nan", "respawn_delay: expected seconds in 0..3600");
  expect_error("respawn_delay: 1", "respawn_delay: has no effect without respawn: true");
  expect_error("respawn: false, respawn_delay: 1",
               "respawn_delay: has no effect without respawn: true");
  expect_error("respawn: true, respawn_dealy: 1", "respawn_dealy: unknown key");
}

TEST(LaunchFile, PassesANamespaceAndRemapsAsRos2Does) {
  usv::testing::TempDir dir;
  const auto f =
      dir.write("l.yaml",
                "arguments:\n  n: {default: \"3\"}\nnodes:\n"
                "  - {name: a, executable: x, args: [--seed, \"1\"], namespace: \"/usv$(arg n)\",\n"
                "     remap: [{from: chart, to: /usv/chart}]}\n"
                "  - {name: b, executable: x, args: [--seed, \"1\"]}\n");
  const auto d = launch::load_launch_file(f, ctx());
  EXPECT_EQ(d.nodes[0].ns, "/usv3");
  EXPECT_EQ(launch::command_line(d.nodes[0]),
            (std::vector<std::string>{"--seed", "1", "--ros-args", "-r", "__ns:=/usv3", "-r",
                                      "chart:=/usv/chart"}));
  // Without either, the command line is the node's args alone, as before namespaces.
  EXPECT_EQ(launch::command_line(d.nodes[1]), (std::vector<std::string>{"--seed", "1"}));
}

TEST(LaunchFile, RejectsANamespaceThatIsNotARos2NameNamingFileNodeAndValue) {
  usv::testing::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"usv1", "must start with '/'"},
      {"/usv//1", "contains '//'"},
      {"/usv1/", "ends with '/'"},
      {"/usv-1", "contains '-'"},
      {"/usv 1", "contains ' '"},
      {"/2usv", "has a token that starts with a digit"},
      {"", "is empty"}};
  for (const auto& [ns, why] : cases) {
    const auto f =
        dir.write("bad.yaml", std::string("nodes:\n  - {name: a, executable: x}\n"
                                          "  - {name: sim3, executable: x, namespace: \"") +
                                  ns + "\"}\n");
    const std::string e = error_of(f);
    EXPECT_NE(e.find(f.string() + ": node sim3: nodes[1].namespace: \"" + ns +
                     "\" is not a valid ROS 2 namespace: it " + why),
              std::string::npos)
        << ns << ": " << e;
  }
  const auto f = dir.write(
      "remap.yaml", "nodes:\n  - {name: p1, executable: x, remap: [{from: chart, to: /a//b}]}\n");
  EXPECT_NE(
      error_of(f).find("node p1: nodes[0].remap[0].to: \"/a//b\" is not a valid ROS 2 topic name"),
      std::string::npos)
      << error_of(f);
  const auto g = dir.write(
      "remap2.yaml", "nodes:\n  - {name: p1, executable: x, remap: [{from: chart, too: /a}]}\n");
  EXPECT_NE(error_of(g), "");
}

// Found by fuzz_launch (fuzz/corpus/fuzz_launch/regression_list_key): a node whose key is a
// YAML complex key (`? args: [...]`) made allow_only() throw yaml-cpp's conversion exception,
// which named neither the file nor the key. It is a ConfigError naming the file now.
TEST(LaunchFile, AComplexKeyIsAConfigErrorNamingTheFile) {
  usv::testing::TempDir dir;
  const auto f = dir.write("l.yaml",
                           "nodes:\n  - name: planner\n    executable: usv_planner_node\n"
                           "    ? args: [--planner-config, x]\n");
  try {
    launch::load_launch_file(f, ctx());
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ": nodes[0]: a key must be a plain name"),
              std::string::npos)
        << e.what();
  }
}

TEST(LaunchFile, ReadsANodesEnvironmentAsRos2LaunchDoesWithSubstitutedValues) {
  usv::testing::TempDir dir;
  const auto f = dir.write(
      "l.yaml",
      "arguments:\n  t: {default: UDPv4}\nnodes:\n"
      "  - {name: a, executable: x, env: [{name: FASTDDS_BUILTIN_TRANSPORTS, value: \"$(arg t)\"},\n"
      "                                   {name: OUT, value: \"$(out)/x\"}]}\n"
      "  - {name: b, executable: x}\n");
  const auto d = launch::load_launch_file(f, ctx());
  using Env = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(d.nodes[0].env, (Env{{"FASTDDS_BUILTIN_TRANSPORTS", "UDPv4"}, {"OUT", "/out/x"}}));
  EXPECT_TRUE(d.nodes[1].env.empty());
}

TEST(LaunchFile, RejectsABadEnvironmentEntryNamingTheFileAndKey) {
  usv::testing::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"[{name: \"1X\", value: a}]", "env[0].name: \"1X\" is not an environment variable name"},
      {"[{name: \"A-B\", value: a}]", "is not an environment variable name"},
      {"[{name: ROS_DOMAIN_ID, value: \"3\"}]", "ROS_DOMAIN_ID is set by usv launch"},
      {"[{name: A}]", "value: missing"},
      {"[{name: A, value: b, vlaue: c}]", "vlaue: unknown key"},
      {"{name: A, value: b}", "env"}};
  for (const auto& [env, why] : cases) {
    const auto f = dir.write("e.yaml", std::string("nodes:\n  - {name: a, executable: x, env: ") + env + "}\n");
    const std::string e = error_of(f);
    EXPECT_NE(e.find("e.yaml"), std::string::npos) << env << ": " << e;
    EXPECT_NE(e.find(why), std::string::npos) << env << ": " << e;
  }
}
