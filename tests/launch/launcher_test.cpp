#include "usv/launch/launcher.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "support/temp_dir.hpp"

using namespace usv;

namespace {
launch::NodeSpec node(const std::string& name, const std::string& executable,
                      std::vector<std::string> args, bool required) {
  launch::NodeSpec spec;
  spec.name = name;
  spec.executable = executable;
  spec.args = std::move(args);
  spec.required = required;
  return spec;
}

launch::NodeSpec shell(const std::string& name, const std::string& script, bool required) {
  return node(name, "/bin/sh", {"-c", script}, required);
}

struct Run {
  int rc;
  std::string output;
  std::vector<launch::NodeExit> exits;
};

launch::NodeSpec respawning(const std::string& name, const std::string& script, int delay_ms) {
  launch::NodeSpec n = shell(name, script, true);
  n.respawn = true;
  n.respawn_delay = std::chrono::milliseconds(delay_ms);
  return n;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

Run run(std::vector<launch::NodeSpec> nodes, int respawn_limit = 5) {
  launch::LaunchDescription d;
  d.file = "test";
  d.nodes = std::move(nodes);
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* out = open_memstream(&buf, &len);
  launch::LauncherOptions o;
  o.out = out;
  o.grace = std::chrono::milliseconds(1000);
  o.respawn_limit = respawn_limit;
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
  EXPECT_NE(r.output.find("stopping the graph: required node sim ended"), std::string::npos)
      << r.output;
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
  const auto r =
      run({shell("stubborn",
                 "trap '' INT TERM; touch " + ready + "; while true; do sleep 0.05; done", false),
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
                      node("sim", "/no/such/usv_node", {}, true)});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("[launch] cannot start sim: cannot execute /no/such/usv_node: No such "
                          "file or directory"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stopping the graph: required node sim could not start"),
            std::string::npos)
      << r.output;
}

TEST(Launcher, RespawnsACrashedNodeAfterItsDelayAndTellsItTheCount) {
  // The worker crashes twice, then stays; the simulator ends the graph once the third
  // instance has written its count. Every instance sees USV_RESPAWN_COUNT.
  const usv::testing::TempDir dir;
  const std::string marks = (dir.path() / "marks").string();
  const auto start = std::chrono::steady_clock::now();
  const auto r = run(
      {respawning("worker",
                  "echo run $USV_RESPAWN_COUNT >> " + marks +
                      "; [ $USV_RESPAWN_COUNT -ge 2 ] || kill -9 $$; "
                      "trap 'exit 0' INT; while true; do sleep 0.05; done",
                  200),
       shell("sim",
             "while [ $(wc -l < " + marks + " 2>/dev/null || echo 0) -lt 3 ]; do sleep 0.02; done",
             true)});
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(count(r.output, "worker killed by signal 9 (Killed)"), 2u) << r.output;
  EXPECT_EQ(count(r.output, "respawning worker in 0.200 s"), 2u) << r.output;
  EXPECT_NE(r.output.find("respawned worker (pid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("respawn 2)"), std::string::npos) << r.output;
  EXPECT_GE(took, 0.4) << "two respawns of 0.2 s each";
  ASSERT_EQ(r.exits.size(), 2u);
  EXPECT_EQ(r.exits[0].respawns, 2);
  EXPECT_TRUE(r.exits[0].ok());
  std::ifstream in(marks);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "run 0\nrun 1\nrun 2\n");
}

TEST(Launcher, SetsANodesEnvironmentOnTopOfItsOwn) {
  // a (required) waits, so b has printed before a's end stops the graph.
  launch::NodeSpec n =
      shell("a", "echo \"T=$FASTDDS_BUILTIN_TRANSPORTS D=$ROS_DOMAIN_ID\"; sleep 0.5", true);
  n.env = {{"FASTDDS_BUILTIN_TRANSPORTS", "UDPv4"}};
  const auto r = run({n, shell("b", "echo \"T=[$FASTDDS_BUILTIN_TRANSPORTS]\"", false)});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("[a] T=UDPv4 D="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[b] T=[]"), std::string::npos) << r.output;
}

TEST(Launcher, RespawnsANodeThatExitsWellUnasked) {
  const usv::testing::TempDir dir;
  const std::string marks = (dir.path() / "marks").string();
  const auto r = run(
      {respawning("worker", "echo x >> " + marks + "; exit 0", 0),
       shell("sim",
             "while [ $(wc -l < " + marks + " 2>/dev/null || echo 0) -lt 3 ]; do sleep 0.02; done",
             true)},
      100);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_GE(count(r.output, "respawning worker"), 2u) << r.output;
}

TEST(Launcher, GivesUpOnACrashLoopAndStopsTheGraph) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = run({respawning("crasher", "exit 7", 10),
                      shell("server", "trap 'exit 0' INT; while true; do sleep 0.05; done", true)},
                     3);
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(count(r.output, "crasher exited with status 7"), 4u) << r.output;
  EXPECT_NE(r.output.find("crasher was respawned 3 times within 60 s: not again"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stopping the graph: required node crasher ended"), std::string::npos)
      << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(Launcher, StopsTheGraphWhenANodeWithoutRespawnIsKilled) {
  const auto r =
      run({respawning("planner", "trap 'exit 0' INT; while true; do sleep 0.05; done", 0),
           shell("simulator", "kill -9 $$", true)});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("[launch] simulator killed by signal 9 (Killed)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stopping the graph: required node simulator ended"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("respawning"), std::string::npos) << r.output;
  ASSERT_EQ(r.exits.size(), 2u);
  EXPECT_TRUE(r.exits[0].ok()) << "the planner stopped cleanly on SIGINT";
  EXPECT_FALSE(r.exits[1].ok());
}

TEST(Launcher, DoesNotRespawnANodeThatEndsWhileTheGraphStops) {
  const auto r = run({respawning("logger", "trap 'exit 3' INT; while true; do sleep 0.05; done", 0),
                      shell("sim", "sleep 0.3", true)});
  EXPECT_EQ(r.output.find("respawning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("logger exited with status 3"), std::string::npos) << r.output;
}
