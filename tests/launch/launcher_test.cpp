#include <gtest/gtest.h>

#include <cstdio>

#include "support/temp_dir.hpp"
#include "usv/launch/launcher.hpp"

using namespace usv;

namespace {
launch::NodeSpec shell(const std::string& name, const std::string& script, bool required) {
  return {name, "/bin/sh", {"-c", script}, required};
}

struct Run {
  int rc;
  std::string output;
  std::vector<launch::NodeExit> exits;
};

Run run(std::vector<launch::NodeSpec> nodes) {
  launch::LaunchDescription d;
  d.file = "test";
  d.nodes = std::move(nodes);
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* out = open_memstream(&buf, &len);
  launch::LauncherOptions o;
  o.out = out;
  o.grace = std::chrono::milliseconds(1000);
  launch::Launcher l(d, o);
  const int rc = l.run();
  std::fclose(out);
  Run r{rc, std::string(buf, len), l.exits()};
  free(buf);
  return r;
}
}  // namespace

TEST(Launcher, PrefixesEveryLineWithTheNodeName) {
  const auto r = run({shell("talker", "echo hello; echo world >&2", true)});
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.output.find("[talker] hello\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[talker] world\n"), std::string::npos) << r.output;
}

TEST(Launcher, StopsTheOthersWhenARequiredNodeEnds) {
  const auto r = run({shell("server", "trap 'exit 0' INT; while true; do sleep 0.05; done", false),
                      shell("sim", "sleep 0.2", true)});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("stopping the graph: required node sim ended"), std::string::npos) << r.output;
}

TEST(Launcher, FailsWhenARequiredNodeFails) {
  const auto r = run({shell("server", "sleep 30", false), shell("sim", "exit 3", true)});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("sim exited with status 3"), std::string::npos) << r.output;
}

TEST(Launcher, FailsWhenANodeDiesEvenIfNotRequired) {
  const auto r = run({shell("flaky", "exit 1", false), shell("sim", "sleep 0.3", true)});
  EXPECT_NE(r.rc, 0);
}

TEST(Launcher, EscalatesToSigkillForANodeThatIgnoresInterrupts) {
  // The simulator ends only once the stubborn node has set its traps, so the stop
  // request cannot arrive before them.
  const usv::testing::TempDir dir;
  const std::string ready = (dir.path() / "traps_set").string();
  const auto start = std::chrono::steady_clock::now();
  const auto r = run({shell("stubborn", "trap '' INT TERM; touch " + ready + "; while true; do sleep 0.05; done", false),
                      shell("sim", "while [ ! -e " + ready + " ]; do sleep 0.01; done", true)});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("sending Killed"), std::string::npos) << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(Launcher, StopsPromptlyWhenANodesChildHoldsItsOutputOpen) {
  // `sleep 30` inherits the node's output pipe; the launcher must neither wait for it
  // to close nor leave it running.
  const auto start = std::chrono::steady_clock::now();
  const auto r = run({shell("server", "sleep 30 & wait", false), shell("sim", "exit 3", true)});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("sim exited with status 3"), std::string::npos) << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10)) << r.output;
}

TEST(Launcher, StopsTheGraphWhenARequiredNodeCannotBeExecuted) {
  const auto r = run({shell("server", "trap 'exit 0' INT; while true; do sleep 0.05; done", false),
                      {"sim", "/no/such/usv_node", {}, true}});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("[launch] cannot start sim: cannot execute /no/such/usv_node: No such "
                          "file or directory"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stopping the graph: required node sim could not start"),
            std::string::npos)
      << r.output;
}
