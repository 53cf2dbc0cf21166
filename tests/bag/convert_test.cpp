// `usv bag convert`: a demo recorded as split, uncompressed files rewritten as one
// zstd file holds every message of every topic, byte for byte and in order, once (a split file
// starts with copies of the latched samples of the one before); topics left out are left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bag_test_util.hpp"
#include "integration/recording_harness.hpp"
#include "usv/bag/bag_tools.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/recorder.hpp"

namespace {

namespace fs = std::filesystem;
using usv::testing::Recording;

class SplitRecording : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new usv::bag::testing::TempDir();
    const fs::path work = fs::path(dir_->file("run"));
    fs::create_directories(work);
    const auto launch = usv::testing::write_demo_launch_file(work);
    run_ = new usv::testing::RecordedRun(usv::testing::record_launch(
        work, launch, {"episodes:=3", "seed:=2"}, usv::testing::unique_domain(71), std::chrono::seconds(120),
        {"--compression", "none", "--chunk-size", "4000", "--max-bag-size", "20000"}));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static usv::bag::testing::TempDir* dir_;
  static usv::testing::RecordedRun* run_;
};

usv::bag::testing::TempDir* SplitRecording::dir_ = nullptr;
usv::testing::RecordedRun* SplitRecording::run_ = nullptr;

int convert(const std::vector<std::string>& args, std::string* out) {
  std::vector<std::string> argv = {usv::testing::bin_dir() + "/usv", "bag", "convert"};
  argv.insert(argv.end(), args.begin(), args.end());
  return usv::testing::run_command(argv, out);
}

}  // namespace

TEST_F(SplitRecording, ConvertedToOneFileItHoldsEveryMessageOnce) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  ASSERT_GE(usv::bag::bag_files(run_->bag.string()).size(), 3u) << "a split recording";
  const fs::path one = dir_->path() / "one.mcap";
  std::string out;
  ASSERT_EQ(convert({run_->bag.string(), "-o", one.string()}, &out), 0) << out;
  const Recording split = usv::testing::load_recording(run_->bag);
  const Recording joined = usv::testing::load_recording(one);
  ASSERT_EQ(joined.messages.size(), split.messages.size());
  for (const auto& [topic, messages] : split.messages) {
    const auto& got = joined.messages.at(topic);
    ASSERT_EQ(got.size(), messages.size()) << topic;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].log_time, messages[i].log_time) << topic << " " << i;
      EXPECT_EQ(got[i].data, messages[i].data) << topic << " " << i;
    }
    EXPECT_EQ(joined.types.at(topic), split.types.at(topic));
  }
  EXPECT_EQ(joined.episodes.size(), 3u);
  // rosbag2's record describes this one file, not the first of the split ones.
  std::size_t total = 0;
  for (const auto& [topic, messages] : split.messages) total += messages.size();
  std::string rosbag2;
  for (const auto& m : usv::bag::McapReader(one.string()).read_metadata()) {
    if (m.name == "rosbag2") rosbag2 = m.metadata.at("serialized_metadata");
  }
  EXPECT_NE(rosbag2.find("message_count: " + std::to_string(total) + "\n"), std::string::npos) << rosbag2;
  EXPECT_NE(rosbag2.find("relative_file_paths:\n  - one.mcap\n"), std::string::npos) << rosbag2;
#ifdef USV_NODE_EXECUTABLE
  // Foxglove's readers (tests/bag/js) decode every message of it from the schemas in it.
  std::string decoded_out;
  ASSERT_EQ(
      usv::testing::run_command(
          {USV_NODE_EXECUTABLE, std::string(USV_BAG_JS_DIR) + "/decode_recording.js", one.string()},
          &decoded_out),
      0)
      << decoded_out;
  const auto decoded = nlohmann::json::parse(decoded_out.substr(decoded_out.find('{')));
  EXPECT_EQ(decoded.at("counts").size(), split.messages.size()) << decoded_out;
  for (const auto& [topic, messages] : split.messages) {
    EXPECT_EQ(decoded.at("counts").value(topic, 0u), messages.size()) << topic;
  }
#endif
  const auto info = usv::bag::info(one.string());
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.chunks_by_compression.count("zstd"), 1u);
  EXPECT_EQ(info.chunks_by_compression.size(), 1u);
}

TEST_F(SplitRecording, ConvertLeavesOutTheTopicsAsked) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const fs::path some = dir_->path() / "some.mcap";
  std::string out;
  ASSERT_EQ(convert({run_->bag.string(), "-o", some.string(), "-x", "^/usv/(plan|belief)$", "--compression", "lz4"},
                    &out),
            0)
      << out;
  const Recording split = usv::testing::load_recording(run_->bag);
  const Recording kept = usv::testing::load_recording(some);
  EXPECT_EQ(kept.count("/usv/plan"), 0u);
  EXPECT_EQ(kept.count("/usv/belief"), 0u);
  ASSERT_GT(split.count("/usv/plan"), 0u);
  EXPECT_EQ(kept.messages.size(), split.messages.size() - 1 - split.messages.count("/usv/belief"));
  EXPECT_EQ(kept.count("/usv/state"), split.count("/usv/state"));
  EXPECT_EQ(usv::bag::info(some.string()).chunks_by_compression.count("lz4"), 1u);
}

// A stretch of the recording: from halfway through the states to the end, with each latched
// topic's last sample from before it (the chart, published once at the start, among them), as
// `play --start-offset` primes them.
TEST_F(SplitRecording, ConvertKeepsAStretchAndTheLatchedSamplesFromBeforeIt) {
  ASSERT_EQ(run_->record_status, 0) << run_->record_log;
  const Recording split = usv::testing::load_recording(run_->bag);
  std::uint64_t first = ~std::uint64_t{0}, last = 0;
  for (const auto& [topic, messages] : split.messages) {
    first = std::min(first, messages.front().log_time);
    last = std::max(last, messages.back().log_time);
  }
  // Between the middle state and the next message of any topic, so that rounding the offset to
  // nanoseconds cannot move a message across it.
  const auto& states = split.messages.at("/usv/state");
  const std::uint64_t middle = states[states.size() / 2].log_time;
  std::uint64_t next = last;
  for (const auto& [topic, messages] : split.messages) {
    for (const auto& m : messages) {
      if (m.log_time > middle) next = std::min(next, m.log_time);
    }
  }
  ASSERT_GT(next, middle + 2);
  const std::uint64_t start = middle + (next - middle) / 2;
  char offset[32];
  std::snprintf(offset, sizeof offset, "%.9f", static_cast<double>(start - first) / 1e9);
  const fs::path stretch = dir_->path() / "stretch.mcap";
  std::string out;
  ASSERT_EQ(convert({run_->bag.string(), "-o", stretch.string(), "--start-offset", offset}, &out),
            0)
      << out;
  const Recording kept = usv::testing::load_recording(stretch);
  ASSERT_EQ(kept.count("/usv/chart"), 1u) << "the latched chart from before the stretch";
  EXPECT_EQ(kept.messages.at("/usv/chart").front().data,
            split.messages.at("/usv/chart").back().data);
  // Every topic of the graph is latched (the lockstep ones too): each keeps its last sample from
  // before the stretch, then the stretch.
  std::size_t in_stretch = 0;
  for (const auto& m : states) in_stretch += m.log_time >= start;
  ASSERT_EQ(kept.count("/usv/state"), in_stretch + 1);
  // The last state before the stretch (the recorder stamps a batch of samples with one time, so
  // the middle state's batch mates share its time).
  const std::size_t before = states.size() - in_stretch - 1;
  EXPECT_EQ(kept.messages.at("/usv/state").front().data, states[before].data);
  EXPECT_EQ(kept.messages.at("/usv/state")[1].data, states[before + 1].data);
  EXPECT_NE(out.find("latched samples from before the offset among them"), std::string::npos)
      << out;
}
