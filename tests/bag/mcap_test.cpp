#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "bag_test_util.hpp"
#include "usv/bag/bag_tools.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {
namespace {

using testing::get_le;
using testing::put_le;
using testing::read_bytes;
using testing::same_message;
using testing::TempDir;
using testing::write_bytes;
using testing::write_sample;

WriterOptions small_chunks(Compression c) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size = 300;  // several chunks from a few dozen messages
  return o;
}

std::vector<Message> sorted_by_log_time(std::vector<Message> messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const Message& a, const Message& b) { return a.log_time < b.log_time; });
  return messages;
}

void expect_same(const std::vector<Message>& actual, const std::vector<Message>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_TRUE(same_message(actual[i], expected[i])) << "message " << i;
  }
}

McapError::Kind error_kind(const std::function<void()>& f) {
  try {
    f();
  } catch (const McapError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no McapError thrown";
  return McapError::Kind::kIo;
}

// Hand-built records, for files our writer would never produce.
struct RawFile {
  std::vector<std::uint8_t> bytes;

  void u8(std::uint8_t v) { bytes.push_back(v); }
  void le(std::vector<std::uint8_t>& out, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  static void str(std::vector<std::uint8_t>& out, const std::string& s) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(s.size() >> (8 * i)));
    out.insert(out.end(), s.begin(), s.end());
  }
  void record(std::vector<std::uint8_t>& out, std::uint8_t op,
              const std::vector<std::uint8_t>& content) {
    out.push_back(op);
    le(out, content.size(), 8);
    out.insert(out.end(), content.begin(), content.end());
  }
  std::vector<std::uint8_t> header() {
    std::vector<std::uint8_t> c;
    str(c, "");
    str(c, "raw");
    return c;
  }
  std::vector<std::uint8_t> channel(std::uint16_t id, const std::string& topic) {
    std::vector<std::uint8_t> c;
    le(c, id, 2);
    le(c, 0, 2);
    str(c, topic);
    str(c, "cdr");
    le(c, 0, 4);
    return c;
  }
  std::vector<std::uint8_t> message(std::uint16_t channel, std::uint64_t t, std::uint8_t payload) {
    std::vector<std::uint8_t> c;
    le(c, channel, 2);
    le(c, 0, 4);
    le(c, t, 8);
    le(c, t, 8);
    c.push_back(payload);
    return c;
  }
  std::vector<std::uint8_t> chunk(const std::vector<std::uint8_t>& records, std::uint64_t start,
                                  std::uint64_t end, const std::string& compression = "") {
    std::vector<std::uint8_t> c;
    le(c, start, 8);
    le(c, end, 8);
    le(c, records.size(), 8);
    le(c, 0, 4);  // CRC not available
    str(c, compression);
    le(c, records.size(), 8);
    c.insert(c.end(), records.begin(), records.end());
    return c;
  }
  void begin() {
    const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    bytes.assign(magic, magic + 8);
    record(bytes, 0x01, header());
  }
  void end_without_summary() {
    std::vector<std::uint8_t> data_end;
    le(data_end, 0, 4);
    record(bytes, 0x0F, data_end);
    std::vector<std::uint8_t> footer;
    le(footer, 0, 8);
    le(footer, 0, 8);
    le(footer, 0, 4);
    record(bytes, 0x02, footer);
    const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    bytes.insert(bytes.end(), magic, magic + 8);
  }
};

class McapCompressionTest : public ::testing::TestWithParam<Compression> {
 protected:
  TempDir dir_;
};

TEST_P(McapCompressionTest, ReadsBackEveryMessageThroughTheSummary) {
  const std::string path = dir_.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(GetParam()));
  McapReader reader(path);
  EXPECT_TRUE(reader.report().summary_present);
  EXPECT_TRUE(reader.report().complete);
  EXPECT_EQ(reader.report().data_crc_checked, 1u);
  EXPECT_EQ(reader.library(), "usv-planning");
  EXPECT_EQ(reader.profile(), "");
  ASSERT_EQ(reader.channels().size(), 2u);
  EXPECT_EQ(reader.channels().at(1).metadata.at("durability"), "transient_local");
  ASSERT_EQ(reader.schemas().size(), 1u);
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  ASSERT_TRUE(reader.statistics().has_value());
  EXPECT_EQ(reader.statistics()->message_count, written.size());
  EXPECT_GT(reader.chunk_indexes().size(), 3u);
  for (const ChunkIndex& ci : reader.chunk_indexes()) {
    EXPECT_EQ(ci.compression, to_string(GetParam()));
    EXPECT_FALSE(ci.message_index_offsets.empty());
  }
  expect_same(reader.read_messages({}, ReadOrder::kFile), written);
  expect_same(reader.read_messages({}, ReadOrder::kLogTime), sorted_by_log_time(written));
}

TEST_P(McapCompressionTest, ReadsBackEveryMessageByLinearScanWithoutTheSummary) {
  const std::string path = dir_.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(GetParam()));
  ReaderOptions options;
  options.force_linear_scan = true;
  McapReader reader(path, options);
  EXPECT_FALSE(reader.report().summary_present);
  EXPECT_EQ(reader.report().data_crc_checked, 1u);
  EXPECT_EQ(reader.report().unreadable_bytes, 0u);
  EXPECT_EQ(reader.channels().size(), 2u);
  expect_same(reader.read_messages({}, ReadOrder::kFile), written);
  expect_same(reader.read_messages({}, ReadOrder::kLogTime), sorted_by_log_time(written));
}

TEST_P(McapCompressionTest, KeepsExactlyTheCompletedChunksAtEveryCutPoint) {
  const std::string path = dir_.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(GetParam()), 40);
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  std::vector<ChunkIndex> chunks;
  std::vector<std::size_t> messages_before_chunk_end;  // cumulative count per chunk
  {
    chunks = McapReader(path).chunk_indexes();
    // Each chunk's cumulative message count, read from the file cut right after that chunk.
    const std::string prefix_path = dir_.file("prefix.mcap");
    std::size_t total = 0;
    for (const ChunkIndex& ci : chunks) {
      write_bytes(prefix_path, bytes, ci.chunk_start_offset + ci.chunk_length);
      total = McapReader(prefix_path).read_messages({}, ReadOrder::kFile).size();
      messages_before_chunk_end.push_back(total);
    }
    ASSERT_EQ(total, written.size());
  }
  const std::string cut_path = dir_.file("cut.mcap");
  std::size_t clean_errors = 0;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    write_bytes(cut_path, bytes, cut);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      if (chunks[i].chunk_start_offset + chunks[i].chunk_length <= cut) {
        expected = messages_before_chunk_end[i];
      }
    }
    try {
      McapReader reader(cut_path);
      const std::vector<Message> got = reader.read_messages({}, ReadOrder::kFile);
      ASSERT_EQ(got.size(), expected) << "cut at " << cut;
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_TRUE(same_message(got[i], written[i])) << "cut at " << cut << " message " << i;
      }
      EXPECT_LE(reader.report().unreadable_bytes, cut);
    } catch (const McapError& e) {
      // Only a file too short to hold its Header may fail; every later cut must read.
      ASSERT_LT(cut, 8u + 9u + 20u) << "cut at " << cut << ": " << e.what();
      ++clean_errors;
    }
  }
  EXPECT_GT(clean_errors, 0u);
}

TEST_P(McapCompressionTest, RecoverRewritesATruncatedFileIntoOneThatReadsWithItsSummary) {
  const std::string path = dir_.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(GetParam()), 80);
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  std::vector<ChunkIndex> chunks = McapReader(path).chunk_indexes();
  ASSERT_GT(chunks.size(), 4u);
  // Cut in the middle of the fourth chunk: three chunks complete.
  const ChunkIndex& fourth = chunks[3];
  const std::string cut_path = dir_.file("killed.mcap");
  write_bytes(cut_path, bytes, fourth.chunk_start_offset + fourth.chunk_length / 2);
  const std::vector<Message> survivors = McapReader(cut_path).read_messages({}, ReadOrder::kFile);
  ASSERT_FALSE(survivors.empty());

  const std::string out_path = dir_.file("recovered.mcap");
  const RecoverResult result = recover(cut_path, out_path);
  EXPECT_FALSE(result.input_was_complete);
  EXPECT_EQ(result.chunks_kept, 3u);
  EXPECT_EQ(result.messages_kept, survivors.size());
  EXPECT_GT(result.unreadable_bytes, 0u);
  EXPECT_FALSE(result.stop_reason.empty());

  McapReader recovered(out_path);
  EXPECT_TRUE(recovered.report().summary_present);
  EXPECT_EQ(recovered.channels().size(), 2u);
  EXPECT_EQ(recovered.schemas().size(), 1u);
  EXPECT_EQ(recovered.chunk_indexes().front().compression, to_string(GetParam()));
  const std::vector<Message> got = recovered.read_messages({}, ReadOrder::kFile);
  expect_same(got, survivors);
  expect_same(got, std::vector<Message>(written.begin(), written.begin() + got.size()));
}

INSTANTIATE_TEST_SUITE_P(EachCompression, McapCompressionTest,
                         ::testing::Values(Compression::kNone, Compression::kLz4,
                                           Compression::kZstd),
                         [](const auto& info) {
                           return info.param == Compression::kNone
                                      ? std::string("none")
                                      : std::string(to_string(info.param));
                         });

TEST(McapReader, FiltersByTopicAndInclusiveTimeRange) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(Compression::kZstd));
  McapReader reader(path);
  MessageFilter filter;
  filter.topics = {"/usv/cmd"};
  filter.start_time = written[10].log_time;
  filter.end_time = written[40].log_time;
  std::vector<Message> expected;
  for (const Message& m : written) {
    if (m.channel_id == 1 && m.log_time >= filter.start_time && m.log_time <= filter.end_time) {
      expected.push_back(m);
    }
  }
  ASSERT_FALSE(expected.empty());
  expect_same(reader.read_messages(filter, ReadOrder::kFile), expected);
  filter.topics = {"/no/such/topic"};
  EXPECT_TRUE(reader.read_messages(filter).empty());
}

TEST(McapReader, RejectsAFileWithTheWrongMagic) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, {});
  std::vector<std::uint8_t> bytes = read_bytes(path);
  bytes[3] = 'X';
  write_bytes(path, bytes);
  try {
    McapReader reader(path);
    FAIL() << "opened a file with wrong magic";
  } catch (const McapError& e) {
    EXPECT_EQ(e.kind(), McapError::Kind::kBadMagic);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.offset(), 0u);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(McapReader, RejectsAFlippedByteInAChunkWithABadCrc) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_chunks(Compression::kNone));
  const ChunkIndex ci = McapReader(path).chunk_indexes().at(1);
  std::vector<std::uint8_t> bytes = read_bytes(path);
  bytes[ci.chunk_start_offset + ci.chunk_length - 3] ^= 0x40;  // inside the last message
  write_bytes(path, bytes);
  ReaderOptions options;
  options.verify_data_crc = false;  // reach the chunk check rather than the data-section one
  McapReader reader(path, options);
  try {
    reader.read_messages();
    FAIL() << "read a corrupt chunk";
  } catch (const McapError& e) {
    EXPECT_EQ(e.kind(), McapError::Kind::kBadCrc);
    EXPECT_EQ(e.offset(), ci.chunk_start_offset);
  }
  // The same flip also breaks the data-section CRC that a default open checks.
  EXPECT_EQ(error_kind([&] { McapReader r(path); }), McapError::Kind::kBadCrc);
  ReaderOptions linear;
  linear.force_linear_scan = true;
  EXPECT_EQ(error_kind([&] { McapReader r(path, linear); }), McapError::Kind::kBadCrc);
}

TEST(McapReader, RejectsAFlippedSummaryByteWithTheSummaryCrc) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, {});
  std::vector<std::uint8_t> bytes = read_bytes(path);
  const std::size_t footer = bytes.size() - 8 - 29;
  const std::uint64_t summary_start = get_le(bytes, footer + 9, 8);
  bytes[summary_start + 20] ^= 0x01;
  write_bytes(path, bytes);
  EXPECT_EQ(error_kind([&] { McapReader r(path); }), McapError::Kind::kBadCrc);
}

TEST(McapReader, RejectsAChunkLengthPastTheEndOfTheFile) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_chunks(Compression::kZstd));
  const ChunkIndex ci = McapReader(path).chunk_indexes().back();
  std::vector<std::uint8_t> bytes = read_bytes(path);
  put_le(bytes, ci.chunk_start_offset + 1, bytes.size() * 2, 8);
  write_bytes(path, bytes);
  ReaderOptions no_crc;
  no_crc.verify_data_crc = false;
  McapReader reader(path, no_crc);
  EXPECT_EQ(error_kind([&] { reader.read_messages(); }), McapError::Kind::kLengthPastEnd);
  ReaderOptions linear;
  linear.force_linear_scan = true;
  EXPECT_EQ(error_kind([&] { McapReader r(path, linear); }), McapError::Kind::kLengthPastEnd);
}

TEST(McapReader, RejectsAnUnknownCompressionString) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_chunks(Compression::kZstd));
  const ChunkIndex ci = McapReader(path).chunk_indexes().front();
  std::vector<std::uint8_t> bytes = read_bytes(path);
  // Chunk content: 8+8+8+4 bytes, then the compression string "zstd".
  const std::size_t name_at = ci.chunk_start_offset + 9 + 28 + 4;
  ASSERT_EQ(std::string(bytes.begin() + name_at, bytes.begin() + name_at + 4), "zstd");
  bytes[name_at + 1] = 'z';
  write_bytes(path, bytes);
  ReaderOptions no_crc;
  no_crc.verify_data_crc = false;
  McapReader reader(path, no_crc);
  try {
    reader.read_messages();
    FAIL() << "decoded an unknown compression";
  } catch (const McapError& e) {
    EXPECT_EQ(e.kind(), McapError::Kind::kUnknownCompression);
    EXPECT_NE(e.problem().find("zztd"), std::string::npos);
  }
}

TEST(McapReader, SkipsUnknownOpcodesInTheDataSectionAndInsideChunks) {
  TempDir dir;
  RawFile raw;
  raw.begin();
  raw.record(raw.bytes, 0x80, {1, 2, 3});  // application extension
  raw.record(raw.bytes, 0x40, {});         // reserved for future MCAP versions
  std::vector<std::uint8_t> records;
  raw.record(records, 0x04, raw.channel(7, "/x"));
  raw.record(records, 0x99, {9, 9, 9, 9});
  raw.record(records, 0x05, raw.message(7, 100, 42));
  raw.record(raw.bytes, 0x06, raw.chunk(records, 100, 100));
  raw.record(raw.bytes, 0xFE, {5});
  raw.end_without_summary();
  const std::string path = dir.file("raw.mcap");
  write_bytes(path, raw.bytes);

  McapReader reader(path);
  EXPECT_TRUE(reader.report().complete);
  EXPECT_FALSE(reader.report().summary_present);
  const std::vector<Message> got = reader.read_messages();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].channel_id, 7);
  EXPECT_EQ(got[0].data, std::vector<std::uint8_t>{42});
}

TEST(McapReader, RejectsAMessageOnAChannelDefinedNowhere) {
  TempDir dir;
  RawFile raw;
  raw.begin();
  std::vector<std::uint8_t> records;
  raw.record(records, 0x05, raw.message(3, 100, 1));
  raw.record(raw.bytes, 0x06, raw.chunk(records, 100, 100));
  raw.end_without_summary();
  const std::string path = dir.file("raw.mcap");
  write_bytes(path, raw.bytes);
  McapReader reader(path);
  EXPECT_EQ(error_kind([&] { reader.read_messages(); }), McapError::Kind::kUnknownChannel);
}

TEST(McapReader, TreatsAZeroFilledTailAsUnreadableBytes) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(Compression::kLz4));
  const ChunkIndex second = McapReader(path).chunk_indexes().at(1);
  std::vector<std::uint8_t> bytes = read_bytes(path);
  // As after a power cut: the file length covers a chunk whose blocks never reached the disk.
  bytes.resize(second.chunk_start_offset + second.chunk_length + 5000);
  std::fill(bytes.begin() + static_cast<long>(second.chunk_start_offset + second.chunk_length),
            bytes.end(), 0);
  write_bytes(path, bytes);
  McapReader reader(path);
  EXPECT_FALSE(reader.report().complete);
  EXPECT_EQ(reader.report().unreadable_bytes, 5000u);
  EXPECT_EQ(reader.chunk_indexes().size(), 2u);
}

TEST(McapWriter, LeavesCompletedChunksReadableBeforeItIsClosed) {
  TempDir dir;
  const std::string path = dir.file("live.mcap");
  McapWriter writer(path, small_chunks(Compression::kZstd));
  const std::uint16_t ch = writer.add_channel(0, "/live", "cdr");
  std::vector<std::uint8_t> payload(100, 7);
  for (int i = 0; i < 20; ++i)
    writer.write(ch, static_cast<Timestamp>(i), 0, payload.data(), payload.size());
  // Nothing flushed by hand: only chunks the writer closed itself are expected on disk.
  McapReader live(path);
  EXPECT_FALSE(live.report().complete);
  const std::size_t on_disk = live.read_messages().size();
  EXPECT_GT(on_disk, 0u);
  EXPECT_LT(on_disk, 20u);
  writer.flush();
  EXPECT_EQ(McapReader(path).read_messages().size(), 20u);
  writer.close();
  EXPECT_TRUE(McapReader(path).report().summary_present);
}

TEST(McapWriter, WritesMetadataAndAttachmentsThatReadBack) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  {
    McapWriter writer(path);
    writer.add_metadata({"run", {{"seed", "7"}, {"git_sha", "abc"}}});
    writer.add_attachment({5, 6, "chart.yaml", "text/yaml", {'a', 'b', 'c'}});
    writer.close();
  }
  McapReader reader(path);
  const std::vector<Metadata> metadata = reader.read_metadata();
  ASSERT_EQ(metadata.size(), 1u);  // no messages: no channel-bytes record either
  EXPECT_EQ(metadata[0].metadata.at("seed"), "7");
  const std::vector<Attachment> attachments = reader.read_attachments();
  ASSERT_EQ(attachments.size(), 1u);
  EXPECT_EQ(attachments[0].name, "chart.yaml");
  EXPECT_EQ(attachments[0].data, (std::vector<std::uint8_t>{'a', 'b', 'c'}));
  ReaderOptions linear;
  linear.force_linear_scan = true;
  EXPECT_EQ(McapReader(path, linear).read_attachments().size(), 1u);
}

TEST(McapInfo, ReportsCountsSizesTimesAndCompressionFromTheSummary) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_chunks(Compression::kLz4));
  std::uint64_t cmd_bytes = 0;
  std::uint64_t cmd_count = 0;
  Timestamp lo = ~Timestamp{0};
  Timestamp hi = 0;
  for (const Message& m : written) {
    lo = std::min(lo, m.log_time);
    hi = std::max(hi, m.log_time);
    if (m.channel_id == 1) {
      cmd_bytes += m.data.size();
      ++cmd_count;
    }
  }
  const BagInfo bi = info(path);
  EXPECT_TRUE(bi.summary_present);
  EXPECT_EQ(bi.message_count, written.size());
  EXPECT_EQ(bi.start_time, lo);
  EXPECT_EQ(bi.end_time, hi);
  EXPECT_EQ(bi.duration, hi - lo);
  EXPECT_EQ(bi.chunks_by_compression.at("lz4"), bi.chunk_count);
  ASSERT_EQ(bi.channels.size(), 2u);
  EXPECT_EQ(bi.channels[1].topic, "/usv/cmd");
  EXPECT_EQ(bi.channels[1].schema_name, "usv_msgs::msg::State");
  EXPECT_EQ(bi.channels[1].schema_encoding, "omgidl");
  EXPECT_EQ(bi.channels[1].message_encoding, "cdr");
  EXPECT_EQ(bi.channels[1].message_count, cmd_count);
  EXPECT_EQ(bi.channels[1].byte_size, cmd_bytes);

  // The same figures from a truncated copy, counted by reading the surviving messages.
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  const std::string cut = dir.file("cut.mcap");
  write_bytes(cut, bytes, bytes.size() - 200);
  const BagInfo partial = info(cut);
  EXPECT_FALSE(partial.summary_present);
  EXPECT_FALSE(partial.complete);
  // The scan stops at DataEnd: what follows it (the cut summary) is not data, so not "lost".
  EXPECT_EQ(partial.unreadable_bytes, 0u);
  EXPECT_EQ(partial.message_count, written.size());
  EXPECT_EQ(partial.channels[1].byte_size, cmd_bytes);
}

TEST(ChannelQos, RoundTripsThroughChannelMetadataSoAPlayerCanRestoreIt) {
  ChannelQos qos;
  qos.durability = Durability::kTransientLocal;
  qos.reliability = Reliability::kReliable;
  qos.history = History::kKeepLast;
  qos.depth = 5;
  KeyValueMap metadata{{"other", "kept"}};
  write_qos(qos, metadata);
  EXPECT_EQ(metadata.at("durability"), "transient_local");
  EXPECT_EQ(metadata.at("history_depth"), "5");
  EXPECT_EQ(metadata.at("other"), "kept");
  ASSERT_TRUE(read_qos(metadata).has_value());
  EXPECT_EQ(*read_qos(metadata), qos);
  EXPECT_FALSE(read_qos({{"other", "x"}}).has_value());
}

TEST(ChannelQos, RejectsABadValueNamingTheKeyAndValue) {
  try {
    read_qos({{"reliability", "sometimes"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reliability"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sometimes"), std::string::npos);
  }
  EXPECT_THROW(read_qos({{"history_depth", "-3"}}), std::invalid_argument);
  EXPECT_THROW(read_qos({{"history_depth", "0"}}), std::invalid_argument);
}

// A rosbag2 file has no keys of ours: the first writer's profile of offered_qos_profiles, in
// Humble's numbers or Jazzy's words, gives the QoS to replay with.
TEST(ChannelQos, ReadsRosbag2OfferedQosProfilesWhenOurKeysAreMissing) {
  const std::string humble =
      "- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n  deadline:\n    sec: "
      "2147483647\n    nsec: 4294967295\n  liveliness: 1\n"
      "- history: 2\n  depth: 0\n  reliability: 2\n  durability: 2\n";
  const auto latched = read_qos({{"offered_qos_profiles", humble}});
  ASSERT_TRUE(latched.has_value());
  EXPECT_EQ(latched->durability, Durability::kTransientLocal);
  EXPECT_EQ(latched->reliability, Reliability::kReliable);
  EXPECT_EQ(latched->history, History::kKeepLast);
  EXPECT_EQ(latched->depth, 1u);
  const auto jazzy = read_qos({{"offered_qos_profiles",
                                "- history: keep_all\n  depth: 0\n  reliability: best_effort\n"
                                "  durability: volatile\n"}});
  ASSERT_TRUE(jazzy.has_value());
  EXPECT_EQ(jazzy->durability, Durability::kVolatile);
  EXPECT_EQ(jazzy->reliability, Reliability::kBestEffort);
  EXPECT_EQ(jazzy->history, History::kKeepAll);
  EXPECT_THROW(read_qos({{"offered_qos_profiles", "- reliability: 7\n"}}), std::invalid_argument);
  // Our keys win when both are there (our own recordings carry both).
  EXPECT_EQ(read_qos({{"durability", "volatile"}, {"offered_qos_profiles", humble}})->durability,
            Durability::kVolatile);
}

TEST(ChannelQos, TurnsRosNamesIntoScopedIdlNames) {
  EXPECT_EQ(ros_name_to_idl_scoped("std_msgs/msg/Header"), "std_msgs::msg::Header");
}

TEST(McapRecover, LeavesNoOutputWhenTheInputIsCorruptRatherThanCut) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_chunks(Compression::kNone));
  const ChunkIndex ci = McapReader(path).chunk_indexes().at(0);
  std::vector<std::uint8_t> bytes = read_bytes(path);
  bytes[ci.chunk_start_offset + ci.chunk_length - 2] ^= 0xFF;
  write_bytes(path, bytes);
  const std::string out = dir.file("out.mcap");
  EXPECT_EQ(error_kind([&] { recover(path, out); }), McapError::Kind::kBadCrc);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".recovering"));
}

}  // namespace
}  // namespace usv::bag
