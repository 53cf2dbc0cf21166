// Nothing lost on the way: a recording played into a recorder that is already running arrives
// whole (every topic, every payload byte), and a recorder or logger that joins a running graph
// under load gets the latched chart and every episode event from the moment it is matched.
//
// Real processes over Fast DDS (the `usv` binary and the node executables). USV_LOSSLESS_REPEATS
// sets the repeats (3 by default; the `slow` ctest entries run 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "bag_test_util.hpp"
#include "integration/recording_harness.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using usv::testing::bin_dir;
using usv::testing::ChildProcess;
using usv::testing::Recording;

int repeats() {
  const char* v = std::getenv("USV_LOSSLESS_REPEATS");
  return v ? std::max(1, std::atoi(v)) : 3;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t count_lines(const fs::path& p) {
  const std::string text = read_text(p);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Two processes that only spin, beside the test's: the load under which the report saw loss.
struct BusyLoops {
  explicit BusyLoops(const fs::path& log) {
    for (int i = 0; i < 2; ++i)
      loops.push_back(std::make_unique<ChildProcess>(
          std::vector<std::string>{"/bin/sh", "-c", "while :; do :; done"}, log));
  }
  std::vector<std::unique_ptr<ChildProcess>> loops;  // SIGKILLed when destroyed
};

// `usv bag record -a` into `out`, returned once its first file exists.
std::unique_ptr<ChildProcess> start_recorder(const fs::path& out, int domain, const fs::path& log) {
  auto p = std::make_unique<ChildProcess>(
      std::vector<std::string>{bin_dir() + "/usv", "bag", "record", "-a", "-o", out.string(),
                               "--domain", std::to_string(domain)},
      log);
  const fs::path first = out / (out.filename().string() + "_0.mcap");
  for (int i = 0; i < 1000 && !fs::exists(first) && p->running(); ++i)
    std::this_thread::sleep_for(10ms);
  return p;
}

int stop(ChildProcess& p) {
  p.signal(SIGINT);
  return p.wait(20s);
}

std::string counts(const Recording& r) {
  std::ostringstream s;
  for (const auto& [topic, m] : r.messages) s << topic << "=" << m.size() << " ";
  return s.str();
}

// Per topic: same number of messages, same payload bytes in the same order.
::testing::AssertionResult same_messages(const Recording& want, const Recording& got) {
  std::ostringstream why;
  for (const auto& [topic, w] : want.messages) {
    const auto it = got.messages.find(topic);
    const std::size_t n = it == got.messages.end() ? 0 : it->second.size();
    if (n != w.size()) {
      why << topic << ": " << n << " of " << w.size() << " messages; ";
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (it->second[i].data != w[i].data) {
        why << topic << ": message " << i << " differs; ";
        break;
      }
    }
  }
  if (why.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << why.str() << "(got " << counts(got) << ")";
}

class LosslessPlayback : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new usv::bag::testing::TempDir();
    const fs::path work = fs::path(dir_->file("demo"));
    fs::create_directories(work);
    const auto launch = usv::testing::write_demo_launch_file(work);
    run_ = new usv::testing::RecordedRun(usv::testing::record_launch(
        work, launch, {"episodes:=5", "seed:=3"}, usv::testing::unique_domain(61)));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static usv::bag::testing::TempDir* dir_;
  static usv::testing::RecordedRun* run_;
};

usv::bag::testing::TempDir* LosslessPlayback::dir_ = nullptr;
usv::testing::RecordedRun* LosslessPlayback::run_ = nullptr;

}  // namespace

TEST_F(LosslessPlayback, PlayIntoARunningRecorderDeliversEveryMessageOnEveryTopic) {
  ASSERT_EQ(run_->launch_status, 0) << run_->launch_log;
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const Recording original = usv::testing::load_recording(run_->bag);
  ASSERT_GT(original.count("/usv/episode"), 100u) << counts(original);
  const int domain = usv::testing::unique_domain(62);
  const int n = repeats();
  int passed = 0;
  for (int i = 0; i < n; ++i) {
    const fs::path out = dir_->path() / ("replay" + std::to_string(i));
    const fs::path log = dir_->path() / ("replay" + std::to_string(i) + ".log");
    auto recorder = start_recorder(out, domain, log);
    // As reported: the recorder has been running for a second when play starts.
    std::this_thread::sleep_for(1s);
    std::string play_out;
    const int play_status = usv::testing::run_command(
        {bin_dir() + "/usv", "bag", "play", run_->bag.string(), "--domain", std::to_string(domain)},
        &play_out);
    const int record_status = stop(*recorder);
    ASSERT_EQ(record_status, 0) << read_text(log);
    const Recording replayed = usv::testing::load_recording(out);
    const auto same = same_messages(original, replayed);
    std::cout << "repeat " << i + 1 << " of " << n << ": play exit " << play_status << ", "
              << (same ? "complete" : "INCOMPLETE") << ": " << counts(replayed) << std::endl;
    EXPECT_EQ(play_status, 0) << play_out;
    EXPECT_TRUE(same) << "repeat " << i + 1 << "\n" << play_out;
    if (play_status == 0 && same) ++passed;
  }
  std::cout << passed << " of " << n << " repeats delivered every message" << std::endl;
}

// rosbag2's --remap and --playback-duration: /usv/state arrives as /replay/state, byte for
// byte, nothing on /usv/state; and only the messages of the first part of the recording.
TEST_F(LosslessPlayback, PlayRemapsATopicAndPlaysOnlyTheDurationAsked) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const Recording original = usv::testing::load_recording(run_->bag);
  std::uint64_t first = ~std::uint64_t{0}, last = 0;
  for (const auto& [topic, messages] : original.messages) {
    first = std::min(first, messages.front().log_time);
    last = std::max(last, messages.back().log_time);
  }
  ASSERT_GT(last, first);
  // A window ending halfway through the states (the graph is up some time before the first),
  // midway between that state and the next message of any topic, so that rounding the
  // duration to nanoseconds cannot move a message across its end.
  const auto& states = original.messages.at("/usv/state");
  const std::uint64_t middle_state = states[states.size() / 2].log_time;
  std::uint64_t next = last;
  for (const auto& [topic, messages] : original.messages) {
    for (const auto& m : messages) {
      if (m.log_time > middle_state) next = std::min(next, m.log_time);
    }
  }
  ASSERT_GT(next, middle_state + 2);
  const auto window_end = middle_state + (next - middle_state) / 2;
  const double duration_s = static_cast<double>(window_end - first) / 1e9;
  Recording want;
  for (const auto& [topic, messages] : original.messages) {
    for (const auto& m : messages) {
      if (m.log_time <= window_end)
        want.messages[topic == "/usv/state" ? "/replay/state" : topic].push_back(m);
    }
  }
  ASSERT_GT(want.count("/replay/state"), 10u);
  ASSERT_LT(want.count("/replay/state"), original.count("/usv/state"));

  const int domain = usv::testing::unique_domain(63);
  const fs::path out = dir_->path() / "remapped";
  const fs::path log = dir_->path() / "remapped.log";
  auto recorder = start_recorder(out, domain, log);
  std::string play_out;
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.9f", duration_s);
  const int play_status = usv::testing::run_command(
      {bin_dir() + "/usv", "bag", "play", run_->bag.string(), "--domain", std::to_string(domain),
       "--remap", "/usv/state:=/replay/state", "--playback-duration", duration, "--no-progress"},
      &play_out);
  ASSERT_EQ(stop(*recorder), 0) << read_text(log);
  EXPECT_EQ(play_status, 0) << play_out;
  const Recording replayed = usv::testing::load_recording(out);
  EXPECT_EQ(replayed.count("/usv/state"), 0u) << counts(replayed);
  EXPECT_EQ(replayed.types.at("/replay/state"), original.types.at("/usv/state"));
  EXPECT_TRUE(same_messages(want, replayed));
  for (const auto& [topic, messages] : replayed.messages) {
    EXPECT_EQ(messages.size(), want.count(topic)) << topic << ": nothing past the window";
  }
}

// A recorder and a logger join the graph while it runs, both cores kept busy: the recorder gets
// the chart and every episode event from its first one to the last, byte for byte as a recorder
// that was there from the start; the logger's episodes are the live logger's.
TEST(LateJoiners, GetTheChartAndEveryEpisodeEventAfterJoiningUnderLoad) {
  usv::bag::testing::TempDir dir;
  const fs::path work = dir.path();
  const BusyLoops busy(work / "busy.log");
  const auto launch = usv::testing::write_demo_launch_file(work);
  const std::string scenario =
      std::string(USV_SOURCE_DIR) + "/config/scenarios/zhoushan_random.yaml";
  const int n = repeats();
  int passed = 0;
  for (int i = 0; i < n; ++i) {
    const int domain = usv::testing::unique_domain(70 + i);
    const std::string tag = std::to_string(i);
    const fs::path live = work / ("live" + tag), late_out = work / ("late_logger" + tag);
    auto early = start_recorder(work / ("early" + tag), domain, work / ("early" + tag + ".log"));
    // 120 episodes, so that the run outlasts the late joiners' start-up: beside two busy loops
    // a node needed 5-25 s from exec to its first line, and a 30-episode run (0.55 s per
    // episode) once ended before both late joiners were up.
    ChildProcess graph({bin_dir() + "/usv", "launch", launch.string(), "--out", live.string(),
                        "--domain", std::to_string(domain), "episodes:=120", "seed:=" + tag},
                       work / ("launch" + tag + ".log"));
    // Join at a different moment each repeat: once the live logger has logged 1 to 4 episodes
    // (episodes.csv is flushed per episode), in the middle of the next.
    const std::size_t lines = 2 + static_cast<std::size_t>(i % 4);  // header + episodes
    for (int k = 0; k < 12000 && graph.running(); ++k) {
      if (count_lines(live / "episodes.csv") >= lines) break;
      std::this_thread::sleep_for(5ms);
    }
    std::cout << "repeat " << i + 1 << ": joining after " << count_lines(live / "episodes.csv") - 1
              << " episodes" << std::endl;
    auto late = start_recorder(work / ("late" + tag), domain, work / ("late" + tag + ".log"));
    ChildProcess logger(
        {bin_dir() + "/usv_logger_node", "--out", late_out.string(), "--domain",
         std::to_string(domain), "--scenario", scenario, "--exit-after-last-episode"},
        work / ("late_logger" + tag + ".log"));
    const fs::path late_log = work / ("late_logger" + tag + ".log");
    for (int k = 0; k < 6000 && graph.running(); ++k) {
      if (read_text(late_log).find("logging to") != std::string::npos) break;
      std::this_thread::sleep_for(10ms);
    }
    std::cout << "repeat " << i + 1 << ": late joiners up after "
              << count_lines(live / "episodes.csv") - 1 << " episodes"
              << (graph.running() ? "" : ", after the graph ended") << std::endl;
    const int graph_status = graph.wait(300s);
    const int logger_status = logger.wait(30s);
    std::this_thread::sleep_for(300ms);
    const int late_status = stop(*late), early_status = stop(*early);
    ASSERT_EQ(graph_status, 0) << read_text(work / ("launch" + tag + ".log"));
    ASSERT_EQ(early_status, 0);
    ASSERT_EQ(late_status, 0) << read_text(work / ("late" + tag + ".log"));
    EXPECT_EQ(logger_status, 0) << read_text(work / ("late_logger" + tag + ".log"));

    const Recording all = usv::testing::load_recording(work / ("early" + tag));
    const Recording got = usv::testing::load_recording(work / ("late" + tag));
    const auto& want_events = all.messages.at("/usv/episode");
    ASSERT_TRUE(all.events.back().last_episode());
    bool ok = got.count("/usv/chart") == 1 &&
              got.messages.at("/usv/chart")[0].data == all.messages.at("/usv/chart")[0].data;
    EXPECT_TRUE(ok) << "repeat " << i + 1 << ": the late recorder has " << got.count("/usv/chart")
                    << " charts";
    std::size_t first = want_events.size();
    if (got.count("/usv/episode") > 0) {
      const auto& g = got.messages.at("/usv/episode");
      for (std::size_t k = 0; k < want_events.size(); ++k) {
        if (want_events[k].data == g[0].data) first = k;
      }
      bool suffix = first + g.size() == want_events.size();
      for (std::size_t k = 0; suffix && k < g.size(); ++k)
        suffix = g[k].data == want_events[first + k].data;
      EXPECT_TRUE(suffix) << "repeat " << i + 1 << ": " << g.size() << " events from event "
                          << first << " of " << want_events.size();
      ok = ok && suffix;
    } else {
      ADD_FAILURE() << "repeat " << i + 1 << ": the late recorder joined after the last event";
      ok = false;
    }
    // The late logger: every episode it logged is the live logger's, and it saw the last one.
    const auto live_json = nlohmann::json::parse(read_text(live / "episodes.json"));
    if (!fs::exists(late_out / "episodes.json")) {
      ADD_FAILURE() << "repeat " << i + 1 << ": the late logger wrote no episodes.json (killed "
                    << "after 30 s without the last episode)";
      continue;
    }
    const auto late_json = nlohmann::json::parse(read_text(late_out / "episodes.json"));
    bool logger_ok = !late_json["episodes"].empty();
    for (const auto& e : late_json["episodes"]) {
      const int index = e["index"].get<int>();
      logger_ok = logger_ok && e == live_json["episodes"][static_cast<std::size_t>(index)];
    }
    logger_ok =
        logger_ok && late_json["episodes"].back()["index"] == live_json["episodes"].back()["index"];
    EXPECT_TRUE(logger_ok) << "repeat " << i + 1 << ": late logger " << late_json["episodes"].size()
                           << " episodes, live " << live_json["episodes"].size();
    std::cout << "repeat " << i + 1 << " of " << n << ": late recorder " << counts(got)
              << "(events from " << first << " of " << want_events.size() << "), late logger "
              << late_json["episodes"].size() << " of " << live_json["episodes"].size()
              << " episodes" << std::endl;
    if (ok && logger_ok && logger_status == 0) ++passed;
  }
  std::cout << passed << " of " << n << " repeats: late joiners complete" << std::endl;
}
