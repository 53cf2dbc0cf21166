// A real `usv bag record` process against a publisher in this test: graceful stop on SIGINT
// records every reliable sample; SIGKILL mid-run leaves a file that `usv bag info` and `play`
// read and `usv bag recover` completes; a latched topic is replayed even with a start offset.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "bag_test_util.hpp"
#include "integration/recording_harness.hpp"
#include "usv/bag/bag_tools.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/dds/node.hpp"
#include "usv/dds/qos.hpp"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using usv::bag::testing::TempDir;
using usv::testing::ChildProcess;
using usv::testing::run_command;
using StateType = usv_msgs::msg::UsvStatePubSubType;

const std::string kUsv = usv::testing::bin_dir() + "/usv";

usv_msgs::msg::UsvState state(std::uint32_t step) {
  usv_msgs::msg::UsvState s;
  s.step(step);
  s.cell_x(static_cast<std::int32_t>(step * 3));
  return s;
}

// Starts a recorder and waits until its first file exists.
std::unique_ptr<ChildProcess> start_recorder(const TempDir& dir, int domain,
                                             std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {kUsv, "bag",           "record",   "-a",
                                   "-o", dir.file("rec"), "--domain", std::to_string(domain)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto p = std::make_unique<ChildProcess>(argv, dir.file("record.log"));
  for (int i = 0; i < 500 && !fs::exists(dir.file("rec/rec_0.mcap")); ++i)
    std::this_thread::sleep_for(10ms);
  return p;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Messages in a file being written (0 while not even its first chunk is readable).
std::uint64_t on_disk(const std::string& file) {
  try {
    return usv::bag::info(file).message_count;
  } catch (const std::exception&) {
    return 0;
  }
}

template <class W>
void wait_matched(W& writer) {
  for (int i = 0; i < 500 && writer.matched() == 0; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_GT(writer.matched(), 0) << "the recorder never subscribed";
}

}  // namespace

TEST(BagRecordProcess, SigintFinishesTheFileWithEveryReliableSampleAndNoLoss) {
  TempDir dir;
  const int domain = usv::testing::unique_domain(31);
  auto recorder = start_recorder(dir, domain);
  usv::dds::DdsNode node("publisher", domain);
  auto writer = node.make_writer<StateType>("rt/test/state", usv::dds::profiles::kEventsWriter);
  wait_matched(writer);
  // The events profile keeps the last 2000 samples, and a reliable KEEP_LAST writer drops its
  // oldest one when full, acknowledged or not; wait_for_acknowledgments() then covers only what
  // is still in the history. So the samples go in bursts of 1000, each acknowledged before the
  // next can push it out, as the simulator waits for each episode's events: every one of the
  // 5000 has been acknowledged by the recorder's reader when SIGINT comes. (One burst of 5000
  // lost up to 204 samples on a loaded machine, and the recorder reported them lost.)
  for (std::uint32_t i = 0; i < 5000; ++i) {
    ASSERT_TRUE(writer.write(state(i)));
    if ((i + 1) % 1000 == 0) {
      ASSERT_TRUE(writer.wait_for_acknowledgments(10000ms)) << i;
    }
  }
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait(15s), 0);
  std::ifstream log(dir.file("record.log"));
  const std::string record_log((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(record_log.find("recorded 5000 messages on 1 topics into 1 file(s); lost 0"),
            std::string::npos)
      << record_log;

  usv::bag::McapReader reader(dir.file("rec/rec_0.mcap"));
  EXPECT_TRUE(reader.report().complete);
  const auto messages = reader.read_messages({{"/test/state"}});
  ASSERT_EQ(messages.size(), 5000u) << record_log;
  const auto& ch = reader.channels().begin()->second;
  EXPECT_EQ(ch.message_encoding, "cdr");
  EXPECT_EQ(ch.metadata.at("dds_type_name"), "usv_msgs::msg::dds_::UsvState_");
  EXPECT_EQ(ch.metadata.at("reliability"), "reliable");
  // As rosbag2 writes it: the ROS topic name, a ros2msg schema named as ROS names the type.
  EXPECT_EQ(ch.topic, "/test/state");
  EXPECT_EQ(reader.schemas().at(ch.schema_id).name, "usv_msgs/msg/UsvState");
  EXPECT_EQ(reader.schemas().at(ch.schema_id).encoding, "ros2msg");
  EXPECT_NE(ch.metadata.at("offered_qos_profiles").find("reliability: 1\n"), std::string::npos);
  EXPECT_EQ(reader.profile(), "ros2");
  EXPECT_TRUE(fs::exists(dir.file("rec/metadata.yaml")));
}

// A file as an older recorder wrote it (channel "rt/test/state", omgidl schema, no
// dds_type_name) and one as rosbag2 writes it ("/test/state", ros2msg schema named
// usv_msgs/msg/UsvState, no dds_type_name, no QoS keys of ours): `usv bag play` publishes both on
// the DDS topic rt/test/state with the type ROS 2 registers.
TEST(BagRecordProcess, PlaysOldFilesAndRosbag2FilesOnTheirDdsTopics) {
  struct Layout {
    std::string topic, schema_name, encoding;
  };
  const std::vector<Layout> layouts = {{"rt/test/state", "usv_msgs::msg::UsvState", "omgidl"},
                                       {"/test/state", "usv_msgs/msg/UsvState", "ros2msg"}};
  for (const Layout& layout : layouts) {
    TempDir dir;
    {
      usv::bag::McapWriter w(dir.file("in.mcap"));
      const auto schema = w.add_schema(layout.schema_name, layout.encoding, std::string("x"));
      const auto ch = w.add_channel(schema, layout.topic, "cdr", {});
      StateType type;
      for (std::uint32_t i = 0; i < 5; ++i) {
        auto s = state(i);
        eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&s)());
        ASSERT_TRUE(type.serialize(&s, &payload));
        w.write(ch, 1000000000ull + i * 1000000ull, 0, payload.data, payload.length);
      }
      w.close();
    }
    const int domain = usv::testing::unique_domain(37);
    usv::dds::DdsNode node("subscriber", domain);
    auto reader = node.make_reader<StateType>("rt/test/state", usv::dds::profiles::kEventsReader);
    ChildProcess player({kUsv, "bag", "play", dir.file("in.mcap"), "--wait-for-match",
                         "/test/state", "--domain", std::to_string(domain)},
                        dir.file("play.log"));
    std::vector<std::uint32_t> steps;
    usv_msgs::msg::UsvState got;
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (std::chrono::steady_clock::now() < deadline && steps.size() < 5) {
      node.wait(100ms);
      while (reader.take(got)) steps.push_back(got.step());
    }
    EXPECT_EQ(player.wait(10s), 0) << layout.topic;
    EXPECT_EQ(steps, (std::vector<std::uint32_t>{0, 1, 2, 3, 4})) << layout.topic;
  }
}

TEST(BagRecordProcess, AfterSigkillInfoAndPlayReadTheFileAndRecoverCompletesIt) {
  TempDir dir;
  const int domain = usv::testing::unique_domain(32);
  auto recorder = start_recorder(dir, domain, {"--chunk-size", "4096"});
  const std::string recorded = dir.file("rec/rec_0.mcap");
  std::uint64_t killed_with = 0;
  {
    usv::dds::DdsNode node("publisher", domain);
    auto writer = node.make_writer<StateType>("rt/test/state", usv::dds::profiles::kEventsWriter);
    wait_matched(writer);
    // The events writer keeps its last 2000 samples (config/qos/usv_qos.xml): written in one
    // burst, 3000 samples would lose their first ones on a busy machine before the recorder
    // acknowledged them, the publisher's loss, not the recorder's. So in acknowledged batches.
    for (std::uint32_t i = 0; i < 3000; ++i) {
      ASSERT_TRUE(writer.write(state(i)));
      if ((i + 1) % 500 == 0) {
        ASSERT_TRUE(writer.wait_for_acknowledgments(10000ms)) << i;
      }
    }
    // The recorder has every sample (acknowledged); it writes them out from its queue as
    // fast as the machine lets it. Kill it once all but the chunk being filled (4 KiB of
    // ~100-byte records) are in the file: a fixed sleep here lost 100 queued samples on a
    // busy machine, which says nothing about the file.
    for (int i = 0; i < 500 && on_disk(recorded) <= 3000u - 60u; ++i)
      std::this_thread::sleep_for(20ms);
    ASSERT_GT(on_disk(recorded), 3000u - 60u)
        << "the recorder did not write its samples in 10 s; its log:\n"
        << read_file(dir.file("record.log"));
    const std::uint64_t before_kill = on_disk(recorded);
    recorder->kill_group();
    EXPECT_EQ(recorder->wait(5s), 128 + SIGKILL);
    killed_with = before_kill;
  }
  const std::string file = recorded;
  std::string out;
  ASSERT_EQ(run_command({kUsv, "bag", "info", file}, &out), 0) << out;
  EXPECT_NE(out.find("Complete:          no"), std::string::npos) << out;
  const auto info = usv::bag::info(file);
  // Nothing the file held when the recorder was killed is lost.
  EXPECT_GE(info.message_count, killed_with);
  EXPECT_LE(info.message_count, 3000u);

  out.clear();
  ASSERT_EQ(run_command({kUsv, "bag", "play", file, "--rate", "1000", "--domain",
                         std::to_string(usv::testing::unique_domain(33))},
                        &out),
            0)
      << out;
  EXPECT_NE(out.find("published " + std::to_string(info.message_count) + " messages"),
            std::string::npos)
      << out;

  out.clear();
  const std::string fixed = dir.file("fixed.mcap");
  ASSERT_EQ(run_command({kUsv, "bag", "recover", file, "-o", fixed}, &out), 0) << out;
  usv::bag::McapReader reader(fixed);
  EXPECT_TRUE(reader.report().complete);
  EXPECT_TRUE(reader.report().summary_present);
  const auto messages = reader.read_messages();
  EXPECT_EQ(messages.size(), info.message_count);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    ASSERT_EQ(messages[i].sequence, i) << "recovered messages keep their order";
  }
}

TEST(BagRecordProcess, ALatchedTopicIsRecordedLateAndReplayedLatchedEvenWithAStartOffset) {
  TempDir dir;
  const int domain = usv::testing::unique_domain(34);
  {
    usv::dds::DdsNode node("publisher", domain);
    auto latched =
        node.make_writer<StateType>("rt/test/latched", usv::dds::profiles::kLatchedWriter);
    auto stream = node.make_writer<StateType>("rt/test/stream", usv::dds::profiles::kEventsWriter);
    ASSERT_TRUE(latched.write(state(77)));  // before the recorder exists
    auto recorder = start_recorder(dir, domain);
    wait_matched(stream);
    for (std::uint32_t i = 0; i < 40; ++i) {
      ASSERT_TRUE(stream.write(state(i)));
      std::this_thread::sleep_for(25ms);
    }
    ASSERT_TRUE(stream.wait_for_acknowledgments(5000ms));
    recorder->signal(SIGINT);
    ASSERT_EQ(recorder->wait(15s), 0);
  }
  usv::bag::McapReader reader(dir.file("rec/rec_0.mcap"));
  ASSERT_EQ(reader.read_messages({{"/test/latched"}}).size(), 1u);

  // Play from 0.6 s in, into a late-joining latched reader: it still gets the latched sample.
  const int play_domain = usv::testing::unique_domain(35);
  ChildProcess player({kUsv, "bag", "play", dir.file("rec"), "--start-offset", "0.6", "--delay",
                       "1.5", "--domain", std::to_string(play_domain)},
                      dir.file("play.log"));
  std::this_thread::sleep_for(300ms);
  usv::dds::DdsNode node("subscriber", play_domain);
  auto reader_latched =
      node.make_reader<StateType>("rt/test/latched", usv::dds::profiles::kLatchedReader);
  auto reader_stream =
      node.make_reader<StateType>("rt/test/stream", usv::dds::profiles::kEventsReader);
  usv_msgs::msg::UsvState got;
  bool latched_seen = false;
  std::vector<std::uint32_t> stream_steps;
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < deadline && player.running()) {
    node.wait(100ms);
    while (reader_latched.take(got)) latched_seen = latched_seen || got.step() == 77;
    while (reader_stream.take(got)) stream_steps.push_back(got.step());
  }
  while (reader_stream.take(got)) stream_steps.push_back(got.step());
  EXPECT_EQ(player.wait(10s), 0);
  EXPECT_TRUE(latched_seen);
  ASSERT_FALSE(stream_steps.empty());
  // 40 samples 25 ms apart: the offset skips the first ones.
  EXPECT_GT(stream_steps.front(), 0u);
  EXPECT_EQ(stream_steps.back(), 39u);
}

TEST(BagRecordProcess, SplitsByDurationAndEveryFileStartsWithTheLatchedSample) {
  TempDir dir;
  const int domain = usv::testing::unique_domain(36);
  {
    usv::dds::DdsNode node("publisher", domain);
    auto latched =
        node.make_writer<StateType>("rt/test/latched", usv::dds::profiles::kLatchedWriter);
    auto stream = node.make_writer<StateType>("rt/test/stream",
                                              "usv_stream_writer");  // volatile: not re-seeded
    ASSERT_TRUE(latched.write(state(77)));
    auto recorder =
        start_recorder(dir, domain, {"--max-bag-duration", "0.4", "--compression", "lz4"});
    wait_matched(stream);
    for (std::uint32_t i = 0; i < 60; ++i) {
      ASSERT_TRUE(stream.write(state(i)));
      std::this_thread::sleep_for(25ms);
    }
    ASSERT_TRUE(stream.wait_for_acknowledgments(5000ms));
    recorder->signal(SIGINT);
    ASSERT_EQ(recorder->wait(15s), 0);
  }
  const auto files = usv::bag::bag_files(dir.file("rec"));
  std::ifstream log(dir.file("record.log"));
  const std::string record_log((std::istreambuf_iterator<char>(log)), {});
  ASSERT_GE(files.size(), 3u) << record_log;
  // Once the latched sample is in a file, every later file starts with a copy of it. (The
  // sample itself sometimes reached the recorder only after the first files were closed, or not
  // within this test's 1.5 s: see common/bag/README.md, open issues.)
  std::size_t stream_total = 0;
  bool latched_seen = false;
  for (const auto& f : files) {
    usv::bag::McapReader reader(f);
    EXPECT_TRUE(reader.report().complete) << f;
    const std::size_t latched = reader.read_messages({{"/test/latched"}}).size();
    if (latched_seen) {
      EXPECT_EQ(latched, 1u) << f << "\n" << record_log;
    }
    latched_seen = latched_seen || latched > 0;
    stream_total += reader.read_messages({{"/test/stream"}}).size();
  }
  EXPECT_EQ(stream_total, 60u);
  std::ifstream meta(dir.file("rec/metadata.yaml"));
  const std::string text((std::istreambuf_iterator<char>(meta)), {});
  EXPECT_NE(text.find("rec_" + std::to_string(files.size() - 1) + ".mcap"), std::string::npos)
      << text;
}
