#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "usv/config/config_node.hpp"
#include "usv/launch/launch_file.hpp"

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
                           "  - {name: a, executable: x, args: [\"$(arg n)\", \"$(out)/f\", \"$(share)\", \"$(domain)\"]}\n");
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
  EXPECT_NE(error_of(f, c).find("planer:=x: no such argument"), std::string::npos) << error_of(f, c);
}

TEST(LaunchFile, RejectsAnUnknownSubstitution) {
  usv::testing::TempDir dir;
  const auto f = dir.write("l.yaml", "nodes:\n  - {name: a, executable: \"$(pkg x)\"}\n");
  EXPECT_NE(error_of(f).find("unknown substitution $(pkg x)"), std::string::npos) << error_of(f);
}

TEST(LaunchFile, RejectsMalformedFiles) {
  usv::testing::TempDir dir;
  EXPECT_NE(error_of(dir.write("a.yaml", "- 1\n")).find("must be a mapping"), std::string::npos);
  EXPECT_NE(error_of(dir.write("b.yaml", "nodes: []\n")).find("at least one node"), std::string::npos);
  EXPECT_NE(error_of(dir.write("c.yaml", "nodes:\n  - {executable: x}\n")).find("name: missing"), std::string::npos);
  EXPECT_NE(error_of(dir.write("d.yaml", "nodes:\n  - {name: a, executable: x, requird: true}\n")).find("requird: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("e.yaml", "nodes:\n  - {name: a, executable: x}\n  - {name: a, executable: y}\n"))
                .find("two nodes are named"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("f.yaml", "nodes: [unclosed\n")).find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of(dir.write("g.yaml", "nodes:\n  - {name: a, executable: x, args: 3}\n")).find("args: expected a list"),
            std::string::npos);
}

TEST(LaunchFile, NamesTheNodeWhoseExecutableIsMissing) {
  usv::testing::TempDir dir;
  auto d = launch::load_launch_file(dir.write("l.yaml", "nodes:\n  - {name: sim, executable: no_such_node_binary}\n"), ctx());
  try {
    launch::resolve_executables(d, dir.path().string());
    FAIL();
  } catch (const launch::LaunchError& e) {
    EXPECT_NE(std::string(e.what()).find("node sim: executable \"no_such_node_binary\" not found"), std::string::npos)
        << e.what();
  }
}
