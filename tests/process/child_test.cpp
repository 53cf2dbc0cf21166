#include "usv/process/child.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <string>

#include "support/temp_dir.hpp"

using usv::process::Child;
using usv::process::spawn;
using usv::process::SpawnError;
using usv::process::SpawnOptions;
using namespace std::chrono_literals;

namespace {

Child shell(const std::string& script, const SpawnOptions& options = {}) {
  return spawn({"/bin/sh", "-c", script}, options);
}

std::string read_all(int fd) {
  std::string out;
  char buf[256];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Forks a go-between that spawns `sleep 30` with `options` and waits; kills the go-between
// with SIGKILL (nothing of it runs after that) and returns how the sleep ended: reaped here,
// the test process its subreaper, within `patience` (nullopt: still running, then killed).
std::optional<int> sleep_after_its_parent_is_killed(const SpawnOptions& options,
                                                    std::chrono::milliseconds patience) {
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  int fds[2];
  if (pipe(fds) != 0) return std::nullopt;
  const pid_t between = fork();
  if (between == 0) {
    close(fds[0]);
    Child sleeper = spawn({"/bin/sleep", "30"}, options);
    const pid_t pid = sleeper.pid();
    (void)!write(fds[1], &pid, sizeof pid);
    pause();
    _exit(0);
  }
  close(fds[1]);
  pid_t sleeper = -1;
  const bool got = read(fds[0], &sleeper, sizeof sleeper) == sizeof sleeper;
  close(fds[0]);
  kill(between, SIGKILL);
  waitpid(between, nullptr, 0);
  std::optional<int> ended;
  for (auto waited = 0ms; got && waited < patience && !ended; waited += 10ms) {
    int status = 0;
    if (waitpid(sleeper, &status, WNOHANG) == sleeper)
      ended = WIFSIGNALED(status) ? WTERMSIG(status) : 1000 + WEXITSTATUS(status);
    else
      usleep(10000);
  }
  if (got && !ended) {
    kill(sleeper, SIGKILL);
    waitpid(sleeper, nullptr, 0);
  }
  prctl(PR_SET_CHILD_SUBREAPER, 0);
  return ended;
}

}  // namespace

// A parent killed outright cannot stop its children: the kernel sends them the parent-death
// signal (SIGTERM unless set), so no child outlives it (usv launch sends its nodes SIGINT).
TEST(Spawn, SignalsTheChildWhenItsParentIsKilled) {
  EXPECT_EQ(sleep_after_its_parent_is_killed({}, 5000ms), SIGTERM);
  SpawnOptions interrupt;
  interrupt.parent_death_signal = SIGINT;
  EXPECT_EQ(sleep_after_its_parent_is_killed(interrupt, 5000ms), SIGINT);
}

TEST(Spawn, LeavesTheChildRunningWhenAskedToSendNothingOnTheParentsDeath) {
  SpawnOptions none;
  none.parent_death_signal = 0;
  EXPECT_EQ(sleep_after_its_parent_is_killed(none, 300ms), std::nullopt);
}

TEST(Spawn, ReportsTheExitCodeOfTheChild) {
  auto child = shell("exit 3");
  const auto status = child.wait();
  EXPECT_EQ(status.exit_code, 3);
  EXPECT_EQ(status.signal, 0);
  EXPECT_EQ(status.shell_code(), 3);
}

TEST(Spawn, ReportsTheSignalThatEndedTheChild) {
  auto child = shell("kill -TERM $$; sleep 5");
  const auto status = child.wait();
  EXPECT_EQ(status.signal, SIGTERM);
  EXPECT_EQ(status.shell_code(), 128 + SIGTERM);
}

TEST(Spawn, ThrowsAnErrorNamingAFileThatCannotBeExecuted) {
  try {
    spawn({"/no/such/usv_binary", "--help"});
    FAIL() << "spawn did not throw";
  } catch (const SpawnError& e) {
    EXPECT_STREQ(e.what(), "cannot execute /no/such/usv_binary: No such file or directory");
  }
}

TEST(Spawn, ThrowsAnErrorNamingAnOutputFileThatCannotBeOpened) {
  SpawnOptions o;
  o.output = SpawnOptions::Output::kTruncateToFile;
  o.output_file = "/no/such/folder/out.log";
  try {
    shell("true", o);
    FAIL() << "spawn did not throw";
  } catch (const SpawnError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/folder/out.log: cannot open"), std::string::npos)
        << e.what();
  }
}

TEST(Spawn, SendsStdoutAndStderrIntoOnePipe) {
  SpawnOptions o;
  o.output = SpawnOptions::Output::kPipe;
  auto child = shell("echo out; echo err >&2", o);
  EXPECT_EQ(child.wait().exit_code, 0);
  ASSERT_GE(child.output_fd(), 0);
  EXPECT_EQ(read_all(child.output_fd()), "out\nerr\n");
}

TEST(Spawn, AppendsOrTruncatesTheOutputFileAsAsked) {
  usv::testing::TempDir dir;
  const std::string log = dir.write("child.log", "before\n").string();
  SpawnOptions o;
  o.output_file = log;
  o.output = SpawnOptions::Output::kAppendToFile;
  shell("echo appended", o).wait();
  EXPECT_EQ(read_file(log), "before\nappended\n");
  o.output = SpawnOptions::Output::kTruncateToFile;
  shell("echo alone", o).wait();
  EXPECT_EQ(read_file(log), "alone\n");
}

TEST(Spawn, SetsTheGivenEnvironmentOverTheParents) {
  setenv("USV_SPAWN_TEST_KEPT", "kept", 1);
  setenv("USV_SPAWN_TEST_SET", "old", 1);
  SpawnOptions o;
  o.output = SpawnOptions::Output::kPipe;
  o.environment = {{"USV_SPAWN_TEST_SET", "new"}};
  auto child = shell("echo $USV_SPAWN_TEST_KEPT $USV_SPAWN_TEST_SET", o);
  child.wait();
  EXPECT_EQ(read_all(child.output_fd()), "kept new\n");
}

TEST(Spawn, StartsTheChildWithSigintDeliverableWhenTheParentBlocksIt) {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  auto child = shell("kill -INT $$; sleep 5");
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  EXPECT_EQ(child.wait().signal, SIGINT);
}

TEST(Spawn, MakesTheChildLeadAProcessGroupOfItsOwn) {
  auto child = shell("sleep 5");
  EXPECT_EQ(getpgid(child.pid()), child.pid());
}

TEST(Spawn, WaitForGivesUpOnAChildStillRunning) {
  auto child = shell("sleep 5");
  EXPECT_FALSE(child.wait_for(50ms).has_value());
  EXPECT_TRUE(child.running());
  child.signal(SIGKILL);
  const auto status = child.wait_for(5s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->signal, SIGKILL);
}

TEST(Spawn, KillsTheWholeGroupWhenTheHandleGoesOutOfScope) {
  SpawnOptions o;
  o.output = SpawnOptions::Output::kPipe;
  pid_t grandchild = -1;
  {
    auto child = shell("sleep 30 & echo $!; wait", o);
    std::string line;
    while (line.find('\n') == std::string::npos) {
      char c;
      if (read(child.output_fd(), &c, 1) == 1) line += c;
    }
    grandchild = std::stoi(line);
    ASSERT_EQ(kill(grandchild, 0), 0);
  }
  // The orphaned sleep is reaped by whoever adopts it; until then it is a zombie.
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    const std::string stat = read_file("/proc/" + std::to_string(grandchild) + "/stat");
    gone = stat.empty() || stat.find(") Z") != std::string::npos;
    if (!gone) usleep(10000);
  }
  EXPECT_TRUE(gone);
}

TEST(Spawn, RunsTheChildInTheWorkingDirectoryGiven) {
  usv::testing::TempDir dir;
  SpawnOptions options;
  options.working_directory = dir.path();
  shell("pwd > here.txt", options).wait();
  EXPECT_EQ(read_file((dir.path() / "here.txt").string()), dir.path().string() + "\n");
}

TEST(Spawn, RefusesAWorkingDirectoryThatDoesNotExist) {
  SpawnOptions options;
  options.working_directory = "/no/such/folder";
  try {
    shell("true", options);
    FAIL() << "spawn did not throw";
  } catch (const SpawnError& e) {
    EXPECT_STREQ(e.what(), "cannot start /bin/sh in /no/such/folder: no such directory");
  }
}
