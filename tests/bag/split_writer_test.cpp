// The split writer through a fake file: what it declares, writes, splits, re-seeds and lists in
// metadata.yaml, without DDS or MCAP encoding; and once through the real McapFileWriter.
#include "split_writer.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "rosbag2_metadata.hpp"
#include "support/temp_dir.hpp"
#include "usv/bag/mcap_reader.hpp"

namespace {

namespace bag = usv::bag;
using bag::BagFileWriter;
using bag::ChannelQos;
using bag::Compression;
using bag::Durability;
using bag::KeyValueMap;
using bag::Message;
using bag::RecordedSample;
using bag::Reliability;
using bag::SplitWriterOptions;
using bag::Statistics;
using bag::Timestamp;
using bag::TopicChannel;
using bag::TopicId;
using bag::TopicRecordStats;
using Clock = std::chrono::steady_clock;
using usv::testing::TempDir;

// What one fake file was told, kept after the split writer lets go of it.
struct FakeFile {
  struct Declared {
    std::uint16_t schema_id;
    std::string topic;
    KeyValueMap metadata;
  };
  struct Written {
    std::uint16_t channel_id;
    Timestamp log_time, publish_time;
    std::vector<std::uint8_t> bytes;
  };
  std::string path;
  std::vector<std::string> schema_names;  // schema id = index + 1
  std::vector<std::string> schema_encodings;
  std::vector<bag::Metadata> metadata;
  std::vector<Declared> channels;  // channel id = index
  std::vector<Written> messages;
  bool closed = false;
  Statistics statistics;

  const std::string& topic_of(const Written& w) const { return channels.at(w.channel_id).topic; }
  std::vector<std::string> topics_written() const {
    std::vector<std::string> out;
    for (const Written& w : messages) out.push_back(topic_of(w));
    return out;
  }
};

// Counts a file's bytes as the payloads written, so size limits are easy to reason about.
class FakeBagFileWriter final : public BagFileWriter {
 public:
  explicit FakeBagFileWriter(std::shared_ptr<FakeFile> file) : file_(std::move(file)) {}

  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string&) override {
    file_->schema_names.push_back(name);
    file_->schema_encodings.push_back(encoding);
    return static_cast<std::uint16_t>(file_->schema_names.size());
  }
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string&,
                            const KeyValueMap& metadata) override {
    file_->channels.push_back({schema_id, topic, metadata});
    return static_cast<std::uint16_t>(file_->channels.size() - 1);
  }
  void write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* data, std::size_t size) override {
    EXPECT_FALSE(file_->closed) << "write after close";
    file_->messages.push_back({channel_id, log_time, publish_time, {data, data + size}});
    bytes_ += size;
  }
  void add_metadata(const bag::Metadata& metadata) override {
    EXPECT_FALSE(file_->closed) << "metadata after close";
    file_->metadata.push_back(metadata);
  }
  void close() override {
    EXPECT_FALSE(file_->closed) << "closed twice";
    file_->closed = true;
    Statistics& s = file_->statistics;
    s.message_count = file_->messages.size();
    for (const auto& m : file_->messages) {
      if (s.message_start_time == 0 || m.log_time < s.message_start_time)
        s.message_start_time = m.log_time;
      s.message_end_time = std::max(s.message_end_time, m.log_time);
    }
  }
  std::uint64_t bytes_written() const override { return bytes_; }
  const Statistics& statistics() const override { return file_->statistics; }

 private:
  std::shared_ptr<FakeFile> file_;
  std::uint64_t bytes_ = 0;
};

struct FakeFiles {
  std::vector<std::shared_ptr<FakeFile>> opened;

  bag::OpenBagFile opener() {
    return [this](const std::string& path) -> std::unique_ptr<BagFileWriter> {
      opened.push_back(std::make_shared<FakeFile>());
      opened.back()->path = path;
      return std::make_unique<FakeBagFileWriter>(opened.back());
    };
  }
};

struct FakeClock {
  Clock::time_point now{};
  bag::SplitWriter::Clock clock() {
    return [this] { return now; };
  }
};

TopicChannel channel(const std::string& topic, Durability durability = Durability::kVolatile,
                     bool with_schema = true) {
  TopicChannel c;
  c.topic = topic;
  c.dds_type_name = "usv_msgs::msg::dds_::State_";
  c.ros_type_name = "usv_msgs/msg/State";
  if (with_schema)
    c.schema_text = "module usv_msgs { module msg { struct State { double x; }; }; };";
  c.qos.durability = durability;
  return c;
}

RecordedSample sample(TopicId topic, Timestamp log_time, std::size_t size = 10,
                      bool latched = false) {
  RecordedSample s;
  s.topic = topic;
  s.log_time = log_time;
  s.publish_time = log_time - 1;
  s.bytes.assign(size, static_cast<std::uint8_t>(log_time));
  s.latched = latched;
  return s;
}

void write(bag::SplitWriter& w, std::vector<RecordedSample> samples) { w.write(samples); }

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class SplitWriter : public ::testing::Test {
 protected:
  SplitWriterOptions options(std::uint64_t max_bytes = 0, double max_duration_s = 0) const {
    SplitWriterOptions o;
    o.folder = (dir.path() / "rec").string();
    o.compression = Compression::kLz4;
    o.max_bytes = max_bytes;
    o.max_duration_s = max_duration_s;
    return o;
  }
  bag::SplitWriter::TopicStats stats_source() {
    return [this] { return topic_stats; };
  }

  TempDir dir;
  FakeFiles files;
  FakeClock clock;
  std::vector<TopicRecordStats> topic_stats;
};

TEST_F(SplitWriter, OpensTheFirstFileAndWritesMetadataAtConstruction) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  ASSERT_EQ(files.opened.size(), 1u);
  EXPECT_EQ(files.opened[0]->path, (dir.path() / "rec" / "rec_0.mcap").string());
  EXPECT_EQ(w.files(), std::vector<std::string>{files.opened[0]->path});
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "rec" / "metadata.yaml"));
}

// The metadata is written beside and renamed over metadata.yaml. Before, a rename that
// failed escaped as a bare filesystem_error; now the error names the file and the reason.
TEST_F(SplitWriter, AMetadataFileItCannotReplaceIsAnErrorNamingIt) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  const auto metadata = dir.path() / "rec" / "metadata.yaml";
  std::filesystem::remove(metadata);
  std::filesystem::create_directories(metadata / "in_the_way");  // a folder, not empty
  try {
    w.close();
    FAIL() << "no error";
  } catch (const std::filesystem::filesystem_error& e) {
    FAIL() << "escaped as filesystem_error: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(metadata.string() + ": cannot replace the recording's metadata: ", 0), 0u)
        << e.what();
  }
}

TEST_F(SplitWriter, RefusesAFolderThatExists) {
  std::filesystem::create_directories(dir.path() / "rec");
  try {
    bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("output path already exists"), std::string::npos);
  }
  EXPECT_TRUE(files.opened.empty());
}

TEST_F(SplitWriter, NamesFilesAfterTheFolderEvenWithATrailingSlash) {
  SplitWriterOptions o = options();
  o.folder += "/";
  bag::SplitWriter w(o, files.opener(), stats_source(), clock.clock());
  EXPECT_EQ(std::filesystem::path(files.opened.at(0)->path).filename(), "rec_0.mcap");
}

TEST_F(SplitWriter, RefusesTheRootFolder) {
  SplitWriterOptions o = options();
  o.folder = "/";
  EXPECT_THROW(bag::SplitWriter(o, files.opener(), stats_source(), clock.clock()),
               std::runtime_error);
}

TEST_F(SplitWriter, DeclaresATopicWithItsSchemaQosAndTypeNames) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  w.add_topic(channel("rt/usv/chart", Durability::kTransientLocal));
  w.add_topic(channel("rt/usv/odd", Durability::kVolatile, false));
  const FakeFile& f = *files.opened[0];
  ASSERT_EQ(f.channels.size(), 2u);
  EXPECT_EQ(f.schema_names, std::vector<std::string>{"usv_msgs::msg::State"});
  EXPECT_EQ(f.channels[0].schema_id, 1u);
  EXPECT_EQ(f.channels[0].topic, "/usv/chart");  // the ROS name
  EXPECT_EQ(f.channels[0].metadata.at(bag::kQosDurabilityKey), "transient_local");
  EXPECT_EQ(f.channels[0].metadata.at(bag::kDdsTypeNameKey), "usv_msgs::msg::dds_::State_");
  EXPECT_EQ(f.channels[0].metadata.at(bag::kRosTypeNameKey), "usv_msgs/msg/State");
  EXPECT_EQ(f.channels[1].schema_id, 0u);  // no IDL: "no schema"
}

// rosbag2's own form: the schema named as ROS names it, encoded ros2msg, and the QoS as rosbag2's
// offered_qos_profiles YAML beside our keys.
TEST_F(SplitWriter, DeclaresARos2msgTopicAsRosbag2Does) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  TopicChannel c = channel("rt/usv/chart", Durability::kTransientLocal);
  c.schema_encoding = bag::SchemaEncoding::kRos2Msg;
  c.schema_text = "float64 x\n";
  c.qos.history = bag::History::kKeepLast;
  c.qos.depth = 7;
  w.add_topic(c);
  const FakeFile& f = *files.opened[0];
  EXPECT_EQ(f.schema_names, std::vector<std::string>{"usv_msgs/msg/State"});
  EXPECT_EQ(f.schema_encodings, std::vector<std::string>{"ros2msg"});
  EXPECT_EQ(f.channels[0].topic, "/usv/chart");
  const std::string qos = f.channels[0].metadata.at(bag::kOfferedQosProfilesKey);
  EXPECT_EQ(qos.rfind("- history: 1\n  depth: 7\n  reliability: 1\n  durability: 1\n", 0), 0u)
      << qos;
}

// Each file ends with rosbag2's Metadata record: that file's own messages and topics.
TEST_F(SplitWriter, EndsEachFileWithARosbag2MetadataRecord) {
  bag::SplitWriter w(options(0, 1.0), files.opener(), stats_source(), clock.clock());
  const TopicId a = w.add_topic(channel("rt/a"));
  write(w, {sample(a, 100)});
  clock.now += std::chrono::seconds(1);
  w.split_if_due();
  w.close();
  ASSERT_EQ(files.opened.size(), 2u);
  for (const auto& f : files.opened) {
    ASSERT_EQ(f->metadata.size(), 1u);
    EXPECT_EQ(f->metadata[0].name, "rosbag2");
    EXPECT_EQ(f->metadata[0].metadata.at("ROS_DISTRO"), "humble");
    const std::string yaml = f->metadata[0].metadata.at("serialized_metadata");
    EXPECT_NE(yaml.find("version: 5\nstorage_identifier: mcap\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("name: /a\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("relative_file_paths:\n  - " +
                        std::filesystem::path(f->path).filename().string() + "\n"),
              std::string::npos)
        << yaml;
  }
}

TEST_F(SplitWriter, WritesSamplesInOrderOnTheirTopicsChannels) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  const TopicId a = w.add_topic(channel("rt/a"));
  const TopicId b = w.add_topic(channel("rt/b"));
  write(w, {sample(b, 100), sample(a, 101), sample(b, 102)});
  const FakeFile& f = *files.opened[0];
  EXPECT_EQ(f.topics_written(), (std::vector<std::string>{"/b", "/a", "/b"}));
  EXPECT_EQ(f.messages[1].log_time, 101u);
  EXPECT_EQ(f.messages[1].publish_time, 100u);
  EXPECT_EQ(f.messages[1].bytes, std::vector<std::uint8_t>(10, 101));
}

TEST_F(SplitWriter, StartsANewFileWhenTheSizeLimitIsReached) {
  bag::SplitWriter w(options(100), files.opener(), stats_source(), clock.clock());
  const TopicId a = w.add_topic(channel("rt/a"));
  write(w, {sample(a, 1, 60)});
  w.split_if_due();
  EXPECT_EQ(files.opened.size(), 1u);  // 60 of 100 bytes
  write(w, {sample(a, 2, 60)});
  w.split_if_due();
  ASSERT_EQ(files.opened.size(), 2u);
  EXPECT_TRUE(files.opened[0]->closed);
  EXPECT_EQ(files.opened[0]->messages.size(), 2u);  // the batch that crossed the limit included
  EXPECT_EQ(files.opened[1]->path, (dir.path() / "rec" / "rec_1.mcap").string());
  EXPECT_EQ(w.files().size(), 2u);
}

TEST_F(SplitWriter, StartsANewFileWhenTheDurationLimitIsReached) {
  bag::SplitWriter w(options(0, 2.0), files.opener(), stats_source(), clock.clock());
  clock.now += std::chrono::milliseconds(1999);
  w.split_if_due();
  EXPECT_EQ(files.opened.size(), 1u);
  clock.now += std::chrono::milliseconds(1);
  w.split_if_due();
  EXPECT_EQ(files.opened.size(), 2u);
  // The new file's age counts from its opening.
  clock.now += std::chrono::milliseconds(1999);
  w.split_if_due();
  EXPECT_EQ(files.opened.size(), 2u);
}

TEST_F(SplitWriter, NeverSplitsWithoutALimit) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  const TopicId a = w.add_topic(channel("rt/a"));
  write(w, {sample(a, 1, 1 << 20)});
  clock.now += std::chrono::hours(24);
  w.split_if_due();
  EXPECT_EQ(files.opened.size(), 1u);
}

TEST_F(SplitWriter, DeclaresEveryTopicAgainInEachNewFileInNameOrder) {
  bag::SplitWriter w(options(0, 1.0), files.opener(), stats_source(), clock.clock());
  w.add_topic(channel("rt/b"));
  w.add_topic(channel("rt/a", Durability::kVolatile, false));
  clock.now += std::chrono::seconds(1);
  w.split_if_due();
  const FakeFile& second = *files.opened.at(1);
  ASSERT_EQ(second.channels.size(), 2u);
  EXPECT_EQ(second.channels[0].topic, "/a");
  EXPECT_EQ(second.channels[0].schema_id, 0u);
  EXPECT_EQ(second.channels[1].topic, "/b");
  EXPECT_EQ(second.channels[1].schema_id, 1u);
}

TEST_F(SplitWriter, ReseedsLatchedSamplesIntoEachNewFile) {
  bag::SplitWriter w(options(0, 1.0), files.opener(), stats_source(), clock.clock());
  const TopicId chart = w.add_topic(channel("rt/chart", Durability::kTransientLocal));
  const TopicId state = w.add_topic(channel("rt/state"));
  write(w, {sample(chart, 10, 5, true), sample(state, 11), sample(chart, 12, 7, true),
            sample(state, 13)});
  clock.now += std::chrono::seconds(1);
  w.split_if_due();
  write(w, {sample(state, 20)});
  clock.now += std::chrono::seconds(1);
  w.split_if_due();

  ASSERT_EQ(files.opened.size(), 3u);
  for (std::size_t i : {1u, 2u}) {
    const FakeFile& f = *files.opened[i];
    ASSERT_FALSE(f.messages.empty()) << "file " << i;
    // The chart's last sample, first in the file, with its original times and bytes.
    EXPECT_EQ(f.topic_of(f.messages[0]), "/chart") << "file " << i;
    EXPECT_EQ(f.messages[0].log_time, 12u);
    EXPECT_EQ(f.messages[0].publish_time, 11u);
    EXPECT_EQ(f.messages[0].bytes, std::vector<std::uint8_t>(7, 12));
  }
  // Volatile samples are not repeated.
  EXPECT_EQ(files.opened[1]->topics_written(), (std::vector<std::string>{"/chart", "/state"}));
  EXPECT_EQ(files.opened[2]->topics_written(), std::vector<std::string>{"/chart"});
}

TEST_F(SplitWriter, DeclaresLaterFilesWithTheUpdatedQos) {
  bag::SplitWriter w(options(0, 1.0), files.opener(), stats_source(), clock.clock());
  const TopicId a = w.add_topic(channel("rt/a"));
  ChannelQos writer_qos;
  writer_qos.durability = Durability::kTransientLocal;
  writer_qos.reliability = Reliability::kBestEffort;
  w.update_topic_qos(a, writer_qos);
  clock.now += std::chrono::seconds(1);
  w.split_if_due();
  EXPECT_EQ(files.opened[0]->channels[0].metadata.at(bag::kQosDurabilityKey), "volatile");
  EXPECT_EQ(files.opened[1]->channels[0].metadata.at(bag::kQosDurabilityKey), "transient_local");
  EXPECT_EQ(files.opened[1]->channels[0].metadata.at(bag::kQosReliabilityKey), "best_effort");
}

TEST_F(SplitWriter, WritesMetadataListingEveryFile) {
  TopicRecordStats chart;
  chart.topic = "rt/chart";
  chart.dds_type_name = "usv_msgs::msg::dds_::Chart_";
  chart.messages = 2;
  chart.qos.reliability = Reliability::kBestEffort;
  chart.lost = 3;
  chart.sequence_gaps = 5;  // missing() = 5
  topic_stats = {chart};

  bag::SplitWriter w(options(0, 1.0), files.opener(), stats_source(), clock.clock());
  const TopicId c = w.add_topic(channel("rt/chart", Durability::kTransientLocal));
  write(w, {sample(c, 100, 4, true), sample(c, 150, 4, true)});
  clock.now += std::chrono::seconds(1);
  w.split_if_due();
  write(w, {sample(c, 300, 4, true)});
  w.close();

  const std::string qos =
      "\"- history: 1\\n  depth: 1\\n  reliability: 2\\n  durability: 2\\n  deadline:\\n    sec: "
      "2147483647\\n    nsec: 4294967295\\n  lifespan:\\n    sec: 2147483647\\n    nsec: "
      "4294967295\\n  liveliness: 1\\n  liveliness_lease_duration:\\n    sec: 2147483647\\n    "
      "nsec: 4294967295\\n  avoid_ros_namespace_conventions: false\"";
  EXPECT_EQ(read_text(dir.path() / "rec" / "metadata.yaml"),
            "rosbag2_bagfile_information:\n"
            "  version: 5\n"
            "  storage_identifier: mcap\n"
            "  duration:\n"
            "    nanoseconds: 200\n"
            "  starting_time:\n"
            "    nanoseconds_since_epoch: 100\n"
            "  message_count: 3\n"
            "  topics_with_message_count:\n"
            "    - topic_metadata:\n"
            "        name: /chart\n"
            "        type: usv_msgs/msg/State\n"
            "        serialization_format: cdr\n"
            "        offered_qos_profiles: " +
                qos +
                "\n"
                "      message_count: 2\n"
                "  compression_format: \"\"\n"
                "  compression_mode: \"\"\n"
                "  relative_file_paths:\n"
                "    - rec_0.mcap\n"
                "    - rec_1.mcap\n"
                "  files:\n"
                "    - path: rec_0.mcap\n"
                "      starting_time:\n"
                "        nanoseconds_since_epoch: 100\n"
                "      duration:\n"
                "        nanoseconds: 50\n"
                "      message_count: 2\n"
                "    - path: rec_1.mcap\n"
                "      starting_time:\n"
                "        nanoseconds_since_epoch: 150\n"
                "      duration:\n"
                "        nanoseconds: 150\n"
                "      message_count: 1\n"
                "# usv bag record: the files of this recording, in order.\n"
                "storage_identifier: mcap\n"
                "compression: \"lz4\"\n"
                "files:\n"
                "  - path: rec_0.mcap\n"
                "    message_count: 2\n"
                "    start_time_ns: 100\n"
                "    end_time_ns: 150\n"
                "  - path: rec_1.mcap\n"
                "    message_count: 1\n"  // the re-seeded copy is not counted
                "    start_time_ns: 150\n"
                "    end_time_ns: 300\n"
                "topics:\n"
                "  - name: /chart\n"
                "    type: usv_msgs::msg::dds_::Chart_\n"
                "    message_count: 2\n"
                "    lost: 5\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "rec" / "metadata.yaml.tmp"));
}

TEST_F(SplitWriter, ListsTheOpenFileWithZeroTimesUntilItIsClosed) {
  bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
  const std::string text = read_text(dir.path() / "rec" / "metadata.yaml");
  EXPECT_NE(text.find("  - path: rec_0.mcap\n    message_count: 0\n    start_time_ns: 0\n"
                      "    end_time_ns: 0\ntopics:\n"),
            std::string::npos)
      << text;
}

TEST_F(SplitWriter, ClosesTheLastFileOnceWhetherClosedOrDestroyed) {
  {
    bag::SplitWriter w(options(), files.opener(), stats_source(), clock.clock());
    w.close();
    EXPECT_TRUE(files.opened[0]->closed);
  }  // the fake fails a second close
  TempDir other;
  SplitWriterOptions o = options();
  o.folder = (other.path() / "rec").string();
  { bag::SplitWriter w(o, files.opener(), stats_source(), clock.clock()); }
  EXPECT_TRUE(files.opened[1]->closed);
}

TEST(SplitWriterWithMcap, WritesCompleteFilesThatReadBackWithTheirChannels) {
  TempDir dir;
  SplitWriterOptions o;
  o.folder = (dir.path() / "rec").string();
  o.max_bytes = 1;  // a new file after every batch
  bag::SplitWriter w(o, bag::mcap_files(bag::WriterOptions{}),
                     [] { return std::vector<TopicRecordStats>{}; });
  const TopicId chart = w.add_topic(channel("rt/chart", Durability::kTransientLocal));
  const TopicId state = w.add_topic(channel("rt/state"));
  write(w, {sample(chart, 1000, 8, true), sample(state, 1001)});
  w.split_if_due();
  write(w, {sample(state, 2000)});
  w.close();

  ASSERT_EQ(w.files().size(), 2u);
  bag::McapReader second(w.files()[1]);
  std::vector<std::string> topics;
  for (const Message& m : second.read_messages())
    topics.push_back(second.channels().at(m.channel_id).topic);
  EXPECT_EQ(topics, (std::vector<std::string>{"/chart", "/state"}));
}

}  // namespace
