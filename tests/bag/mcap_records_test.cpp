// The MCAP codec on its own: every record encodes and parses back to itself, the framing loop
// names what did not fit, and a writer writing to memory gives the bytes a reader reads back
// (and the very bytes of a file the writer wrote before the codec was redesigned).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bag_test_util.hpp"
#include "crc32.hpp"
#include "record_reader.hpp"
#include "records.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_io.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {
namespace {

using detail::ByteCursor;
using detail::Record;
using detail::RecordReader;
using detail::RecordSpan;
using detail::SpanInput;
using testing::read_bytes;
using testing::same_message;
using testing::TempDir;
using testing::write_sample;

const std::string kName = "memory";

// Encodes `record` alone into `bytes`, checks that the framing loop finds exactly one record
// of `opcode` spanning all of them, and returns what `parse` makes of its content. A parsed
// Message or Chunk record points into `bytes`, so the caller keeps them (ASan found the test
// reading them after they were freed).
template <typename R, typename Parse>
auto round_trip(const R& record, Opcode opcode, Parse parse, std::vector<std::uint8_t>& bytes) {
  MemoryOutput out;
  detail::write(out, record);
  bytes = out.bytes();
  EXPECT_EQ(out.size(), bytes.size());
  SpanInput input(bytes.data(), bytes.size(), kName);
  RecordReader reader(input, 0, bytes.size(), RecordSpan{"test", true, 0});
  const Record* r = reader.next();
  EXPECT_NE(r, nullptr);
  EXPECT_EQ(r->opcode, static_cast<std::uint8_t>(opcode));
  EXPECT_EQ(r->length + detail::kRecordHeaderSize, bytes.size());
  ByteCursor c = reader.cursor(detail::record_name(r->opcode));
  auto parsed = parse(c);
  EXPECT_EQ(c.remaining(), 0u) << "parser left bytes of the record unread";
  EXPECT_EQ(reader.next(), nullptr);
  EXPECT_FALSE(reader.problem());
  return parsed;
}

// For records whose parse copies what it reads.
template <typename R, typename Parse>
auto round_trip(const R& record, Opcode opcode, Parse parse) {
  using Parsed = decltype(parse(std::declval<ByteCursor&>()));
  static_assert(!std::is_same_v<Parsed, detail::MessageRecord> &&
                    !std::is_same_v<Parsed, detail::ChunkRecord>,
                "a parsed Message or Chunk record points into the bytes: pass them in");
  std::vector<std::uint8_t> bytes;
  return round_trip(record, opcode, parse, bytes);
}

McapError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const McapError& e) {
    return e;
  }
  ADD_FAILURE() << "no McapError thrown";
  return McapError(McapError::Kind::kIo, "", 0, "");
}

TEST(McapRecords, HeaderRoundTrips) {
  const detail::Header h =
      round_trip(detail::Header{"ros2", "usv-planning"}, Opcode::kHeader, detail::parse_header);
  EXPECT_EQ(h.profile, "ros2");
  EXPECT_EQ(h.library, "usv-planning");
}

TEST(McapRecords, FooterRoundTrips) {
  const detail::Footer f =
      round_trip(detail::Footer{1234, 5678, 0xDEADBEEF}, Opcode::kFooter, detail::parse_footer);
  EXPECT_EQ(f.summary_start, 1234u);
  EXPECT_EQ(f.summary_offset_start, 5678u);
  EXPECT_EQ(f.summary_crc, 0xDEADBEEFu);
}

TEST(McapRecords, SchemaRoundTrips) {
  const Schema in{7, "a::B", "omgidl", {1, 2, 3, 0, 255}};
  const Schema s = round_trip(in, Opcode::kSchema, detail::parse_schema);
  EXPECT_EQ(s.id, 7);
  EXPECT_EQ(s.name, in.name);
  EXPECT_EQ(s.encoding, in.encoding);
  EXPECT_EQ(s.data, in.data);
}

TEST(McapRecords, ChannelRoundTrips) {
  const Channel in{3, 7, "/usv/state", "cdr", {{"durability", "volatile"}, {"k", ""}}};
  const Channel c = round_trip(in, Opcode::kChannel, detail::parse_channel);
  EXPECT_EQ(c.id, 3);
  EXPECT_EQ(c.schema_id, 7);
  EXPECT_EQ(c.topic, in.topic);
  EXPECT_EQ(c.message_encoding, in.message_encoding);
  EXPECT_EQ(c.metadata, in.metadata);
}

TEST(McapRecords, MessageRoundTrips) {
  const Message in{4, 99, 1'000'000'123, 1'000'000'000, {9, 8, 7}};
  std::vector<std::uint8_t> bytes;
  const Message m =
      detail::to_message(round_trip(in, Opcode::kMessage, detail::parse_message, bytes));
  EXPECT_TRUE(same_message(m, in));
  const Message empty = detail::to_message(
      round_trip(Message{1, 0, 5, 5, {}}, Opcode::kMessage, detail::parse_message, bytes));
  EXPECT_TRUE(empty.data.empty());
}

TEST(McapRecords, ChunkRoundTripsWithItsRecordsAndFileOffset) {
  const std::vector<std::uint8_t> records = {5, 0, 0, 0, 0, 0, 0, 0, 0};
  detail::ChunkRecord in;
  in.message_start_time = 10;
  in.message_end_time = 20;
  in.uncompressed_size = records.size();
  in.uncompressed_crc = detail::crc32(records.data(), records.size());
  in.records = records.data();
  in.records_size = records.size();
  std::vector<std::uint8_t> bytes;
  const detail::ChunkRecord c = round_trip(in, Opcode::kChunk, detail::parse_chunk, bytes);
  EXPECT_EQ(c.message_start_time, 10u);
  EXPECT_EQ(c.message_end_time, 20u);
  EXPECT_EQ(c.uncompressed_size, records.size());
  EXPECT_EQ(c.uncompressed_crc, in.uncompressed_crc);
  EXPECT_EQ(c.compression, "");
  EXPECT_EQ(std::vector<std::uint8_t>(c.records, c.records + c.records_size), records);
  // Opcode and length (9), three u64, the CRC and the empty compression string (4 + 4), the
  // records' length (8).
  EXPECT_EQ(c.records_file_offset, 9u + 24 + 4 + 4 + 8);
  EXPECT_EQ(detail::decompress_records(c, 1 << 20, kName, 0), records);
}

TEST(McapRecords, MessageIndexRoundTrips) {
  const detail::MessageIndex in{2, {{100, 0}, {90, 31}, {110, 62}}};
  const detail::MessageIndex m = round_trip(in, Opcode::kMessageIndex, detail::parse_message_index);
  EXPECT_EQ(m.channel_id, 2);
  EXPECT_EQ(m.records, in.records);
}

TEST(McapRecords, ChunkIndexRoundTrips) {
  ChunkIndex in;
  in.message_start_time = 1;
  in.message_end_time = 2;
  in.chunk_start_offset = 3;
  in.chunk_length = 4;
  in.message_index_offsets = {{0, 5}, {9, 6}};
  in.message_index_length = 7;
  in.compression = "zstd";
  in.compressed_size = 8;
  in.uncompressed_size = 9;
  const ChunkIndex c = round_trip(in, Opcode::kChunkIndex, detail::parse_chunk_index);
  EXPECT_EQ(c.message_start_time, 1u);
  EXPECT_EQ(c.message_end_time, 2u);
  EXPECT_EQ(c.chunk_start_offset, 3u);
  EXPECT_EQ(c.chunk_length, 4u);
  EXPECT_EQ(c.message_index_offsets, in.message_index_offsets);
  EXPECT_EQ(c.message_index_length, 7u);
  EXPECT_EQ(c.compression, "zstd");
  EXPECT_EQ(c.compressed_size, 8u);
  EXPECT_EQ(c.uncompressed_size, 9u);
}

TEST(McapRecords, AttachmentRoundTripsWithACrcThatChecks) {
  const Attachment in{11, 12, "notes.txt", "text/plain", {'h', 'i'}};
  const Attachment a = round_trip(in, Opcode::kAttachment, [](ByteCursor& c) {
    return detail::parse_attachment(c, detail::CheckCrc::kYes);
  });
  EXPECT_EQ(a.log_time, 11u);
  EXPECT_EQ(a.create_time, 12u);
  EXPECT_EQ(a.name, in.name);
  EXPECT_EQ(a.media_type, in.media_type);
  EXPECT_EQ(a.data, in.data);
}

TEST(McapRecords, AttachmentWithAFlippedDataByteFailsItsCrcNamingTheAttachment) {
  MemoryOutput out;
  detail::write(out, Attachment{11, 12, "notes.txt", "text/plain", {'h', 'i'}});
  std::vector<std::uint8_t> bytes = out.bytes();
  bytes[bytes.size() - 5] ^= 0x01;  // the last data byte, just before the CRC
  ByteCursor c(bytes.data() + 9, bytes.size() - 9, kName, 109, "Attachment");
  const McapError e = error_of([&] { detail::parse_attachment(c, detail::CheckCrc::kYes); });
  EXPECT_EQ(e.kind(), McapError::Kind::kBadCrc);
  EXPECT_EQ(e.offset(), 100u);
  EXPECT_NE(e.problem().find("'notes.txt'"), std::string::npos) << e.what();
  ByteCursor unchecked(bytes.data() + 9, bytes.size() - 9, kName, 109, "Attachment");
  EXPECT_EQ(detail::parse_attachment(unchecked, detail::CheckCrc::kNo).data[1], 'i' ^ 0x01);
}

TEST(McapRecords, AttachmentIndexRoundTrips) {
  const AttachmentIndex in{100, 50, 11, 12, 2, "notes.txt", "text/plain"};
  const AttachmentIndex a =
      round_trip(in, Opcode::kAttachmentIndex, detail::parse_attachment_index);
  EXPECT_EQ(a.offset, 100u);
  EXPECT_EQ(a.length, 50u);
  EXPECT_EQ(a.log_time, 11u);
  EXPECT_EQ(a.create_time, 12u);
  EXPECT_EQ(a.data_size, 2u);
  EXPECT_EQ(a.name, in.name);
  EXPECT_EQ(a.media_type, in.media_type);
}

TEST(McapRecords, StatisticsRoundTrip) {
  Statistics in;
  in.message_count = 1;
  in.schema_count = 2;
  in.channel_count = 3;
  in.attachment_count = 4;
  in.metadata_count = 5;
  in.chunk_count = 6;
  in.message_start_time = 7;
  in.message_end_time = 8;
  in.channel_message_counts = {{0, 9}, {65535, 10}};
  const Statistics s = round_trip(in, Opcode::kStatistics, detail::parse_statistics);
  EXPECT_EQ(s.message_count, 1u);
  EXPECT_EQ(s.schema_count, 2);
  EXPECT_EQ(s.channel_count, 3u);
  EXPECT_EQ(s.attachment_count, 4u);
  EXPECT_EQ(s.metadata_count, 5u);
  EXPECT_EQ(s.chunk_count, 6u);
  EXPECT_EQ(s.message_start_time, 7u);
  EXPECT_EQ(s.message_end_time, 8u);
  EXPECT_EQ(s.channel_message_counts, in.channel_message_counts);
}

TEST(McapRecords, MetadataRoundTrips) {
  const Metadata in{"run", {{"seed", "1"}, {"who", "test"}}};
  const Metadata m = round_trip(in, Opcode::kMetadata, detail::parse_metadata);
  EXPECT_EQ(m.name, "run");
  EXPECT_EQ(m.metadata, in.metadata);
}

TEST(McapRecords, MetadataIndexRoundTrips) {
  const MetadataIndex m = round_trip(MetadataIndex{300, 40, "run"}, Opcode::kMetadataIndex,
                                     detail::parse_metadata_index);
  EXPECT_EQ(m.offset, 300u);
  EXPECT_EQ(m.length, 40u);
  EXPECT_EQ(m.name, "run");
}

TEST(McapRecords, SummaryOffsetRoundTrips) {
  const detail::SummaryOffset s = round_trip(detail::SummaryOffset{Opcode::kChunkIndex, 1000, 200},
                                             Opcode::kSummaryOffset, detail::parse_summary_offset);
  EXPECT_EQ(s.group_opcode, Opcode::kChunkIndex);
  EXPECT_EQ(s.group_start, 1000u);
  EXPECT_EQ(s.group_length, 200u);
}

TEST(McapRecords, DataEndRoundTrips) {
  EXPECT_EQ(round_trip(detail::DataEnd{0x12345678}, Opcode::kDataEnd, detail::parse_data_end)
                .data_section_crc,
            0x12345678u);
}

TEST(McapRecords, FooterCrcCoversTheSummaryThroughTheFootersOffsetFields) {
  MemoryOutput out;
  detail::write(out, Metadata{"summary stand-in", {}});
  const std::size_t summary_size = out.bytes().size();
  detail::write_footer_with_summary_crc(out, 8, 16);
  const std::vector<std::uint8_t>& bytes = out.bytes();
  ASSERT_EQ(bytes.size(), summary_size + detail::kFooterRecordSize);
  const std::uint32_t expected = detail::crc32(bytes.data(), summary_size + 9 + 8 + 8);
  EXPECT_EQ(detail::load_le(&bytes[bytes.size() - 4], 4), expected);
}

TEST(McapRecords, AFieldPastTheRecordsEndNamesTheRecordAndTheField) {
  MemoryOutput out;
  detail::write(out, Schema{1, "a::B", "omgidl", {1, 2, 3}});
  const std::vector<std::uint8_t>& bytes = out.bytes();
  // Cut inside the data: the content ends two bytes early.
  ByteCursor c(bytes.data() + 9, bytes.size() - 9 - 2, kName, 1009, "Schema");
  const McapError e = error_of([&] { detail::parse_schema(c); });
  EXPECT_EQ(e.kind(), McapError::Kind::kLengthPastEnd);
  EXPECT_NE(e.problem().find("Schema field 'data' needs 3 bytes, record has 1 left"),
            std::string::npos)
      << e.what();
}

TEST(McapFraming, ReportsARecordHeaderCutOffWithTheBytesThatAreLeft) {
  MemoryOutput out;
  detail::write(out, detail::DataEnd{1});
  std::vector<std::uint8_t> bytes = out.bytes();
  bytes.push_back(0x05);  // an opcode, then nothing
  bytes.push_back(0x01);
  SpanInput input(bytes.data(), bytes.size(), kName);
  RecordReader reader(input, 0, bytes.size(), RecordSpan{"summary", true, 500});
  ASSERT_NE(reader.next(), nullptr);
  EXPECT_EQ(reader.next(), nullptr);
  ASSERT_TRUE(reader.problem());
  EXPECT_TRUE(reader.problem()->header_cut);
  const McapError e = reader.framing_error();
  EXPECT_EQ(e.kind(), McapError::Kind::kLengthPastEnd);
  EXPECT_EQ(e.offset(), 500u + 13);
  EXPECT_NE(e.problem().find("summary: record at byte 513 needs 9 bytes of opcode and length, "
                             "only 2 left"),
            std::string::npos)
      << e.what();
}

TEST(McapFraming, ReportsALengthPastTheEndWithTheOpcodeClaimAndWhatIsLeft) {
  MemoryOutput out;
  detail::write(out, Message{1, 2, 3, 4, {1, 2, 3, 4, 5}});
  std::vector<std::uint8_t> bytes = out.bytes();
  bytes.resize(bytes.size() - 3);  // the payload is cut short
  SpanInput input(bytes.data(), bytes.size(), kName);
  RecordReader reader(input, 0, bytes.size(), RecordSpan{"chunk at byte 70", false, 123});
  EXPECT_EQ(reader.next(), nullptr);
  ASSERT_TRUE(reader.problem());
  EXPECT_FALSE(reader.problem()->header_cut);
  EXPECT_EQ(reader.problem()->opcode, 0x05);
  const McapError e = reader.framing_error();
  EXPECT_EQ(e.kind(), McapError::Kind::kLengthPastEnd);
  EXPECT_EQ(e.offset(), 123u);  // inside a chunk: the chunk's records field
  EXPECT_NE(e.problem().find("chunk at byte 70: record (opcode 0x05) at uncompressed offset 0 "
                             "claims 27 bytes, only 24 left"),
            std::string::npos)
      << e.what();
}

TEST(McapFraming, ReadsEveryRecordOfARunInOrderAndStopsCleanlyAtItsEnd) {
  MemoryOutput out;
  detail::write(out, detail::Header{"", "x"});
  detail::write(out, Channel{1, 0, "/a", "cdr", {}});
  detail::write(out, Message{1, 0, 5, 5, {42}});
  const std::vector<std::uint8_t>& bytes = out.bytes();
  SpanInput input(bytes.data(), bytes.size(), kName);
  RecordReader reader(input, 0, bytes.size(), RecordSpan{"data section", true, 0});
  std::vector<std::uint8_t> opcodes;
  while (const Record* r = reader.next()) opcodes.push_back(r->opcode);
  EXPECT_EQ(opcodes, (std::vector<std::uint8_t>{0x01, 0x04, 0x05}));
  EXPECT_FALSE(reader.problem());
  EXPECT_EQ(reader.position(), bytes.size());
}

TEST(McapOutput, CarriesTheCrcOfWhatWasWrittenSinceTheLastReset) {
  MemoryOutput out;
  const std::uint8_t a[] = {1, 2, 3};
  const std::uint8_t b[] = {4, 5};
  out.write(a, sizeof(a));
  out.write(b, sizeof(b));
  const std::uint8_t all[] = {1, 2, 3, 4, 5};
  EXPECT_EQ(out.crc(), detail::crc32(all, sizeof(all)));
  out.reset_crc();
  out.write(b, sizeof(b));
  EXPECT_EQ(out.crc(), detail::crc32(b, sizeof(b)));
  EXPECT_EQ(out.size(), 7u);
  out.clear();
  EXPECT_EQ(out.size(), 0u);
  EXPECT_TRUE(out.bytes().empty());
  EXPECT_EQ(out.crc(), 0u);
}

WriterOptions small_uncompressed_chunks() {
  WriterOptions o;
  o.compression = Compression::kNone;
  o.chunk_size = 300;
  return o;
}

TEST(McapWriterToMemory, WritesTheBytesTheFileWriterWritesAndTheReaderReadsThemBack) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_uncompressed_chunks(), 24);

  MemoryOutput memory;
  {
    McapWriter writer(memory, small_uncompressed_chunks());
    const std::uint16_t schema = writer.add_schema(
        "usv_msgs::msg::State", "omgidl",
        std::string("module usv_msgs { module msg { struct State { double x; }; }; };"));
    writer.add_channel(schema, "/usv/state", "cdr", {{"durability", "volatile"}});
    writer.add_channel(schema, "/usv/cmd", "cdr", {{"durability", "transient_local"}});
    for (const Message& m : written) writer.write(m);
    writer.close();
    EXPECT_EQ(writer.bytes_written(), memory.bytes().size());
  }
  EXPECT_EQ(memory.bytes(), read_bytes(path));

  McapReader reader(std::make_unique<MemoryInput>(memory.bytes()));
  EXPECT_TRUE(reader.report().summary_present);
  EXPECT_EQ(reader.report().data_crc_checked, 1u);
  const std::vector<Message> got = reader.read_messages({}, ReadOrder::kFile);
  ASSERT_EQ(got.size(), written.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(same_message(got[i], written[i])) << i;
}

// tests/bag/data/sample_none_300_24.mcap was written by write_sample(path, 24 messages,
// uncompressed 300-byte chunks) before the codec was redesigned: the format must not drift.
TEST(McapWriterToMemory, WritesTheSameBytesAsTheWriterBeforeTheCodecRedesign) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_uncompressed_chunks(), 24);
  const std::vector<std::uint8_t> golden =
      read_bytes(std::string(USV_BAG_TEST_DATA_DIR) + "/sample_none_300_24.mcap");
  ASSERT_FALSE(golden.empty());
  EXPECT_EQ(read_bytes(path), golden);
}

// Built from the encoders: a file without a summary that defines channel 1 twice, differently.
TEST(McapReaderFromMemory, KeepsTheFirstDefinitionOfAChannelId) {
  MemoryOutput out;
  detail::write_magic(out);
  detail::write(out, detail::Header{"", "test"});
  detail::write(out, Channel{1, 0, "/first", "cdr", {}});
  detail::write(out, Channel{1, 0, "/second", "cdr", {}});
  detail::write(out, Message{1, 0, 5, 5, {42}});
  detail::write(out, detail::DataEnd{out.crc()});
  detail::write(out, detail::Footer{});
  detail::write_magic(out);
  McapReader reader(std::make_unique<MemoryInput>(out.bytes()));
  EXPECT_TRUE(reader.report().complete);
  EXPECT_FALSE(reader.report().summary_present);
  EXPECT_EQ(reader.report().data_crc_checked, 1u);
  ASSERT_EQ(reader.channels().size(), 1u);
  EXPECT_EQ(reader.channels().at(1).topic, "/first");
  const std::vector<Message> got = reader.read_messages();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data, std::vector<std::uint8_t>{42});
}

TEST(MessageView, StopsReadingWhenTheLoopIsLeft) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  const std::vector<Message> written = write_sample(path, small_uncompressed_chunks(), 60);
  // Break the last chunk: a view left before reaching it never reads it.
  std::vector<std::uint8_t> bytes = read_bytes(path);
  const ChunkIndex last = McapReader(path).chunk_indexes().back();
  bytes[last.chunk_start_offset + last.chunk_length - 1] ^= 0xFF;
  testing::write_bytes(path, bytes);
  ReaderOptions options;
  options.verify_data_crc = false;
  McapReader reader(path, options);

  std::vector<Message> first;
  for (const ChannelMessage& m : reader.messages({}, ReadOrder::kFile)) {
    first.push_back(m.message);
    if (first.size() == 3) break;
  }
  ASSERT_EQ(first.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(same_message(first[i], written[i]));
  EXPECT_EQ(error_of([&] { reader.read_messages({}, ReadOrder::kFile); }).kind(),
            McapError::Kind::kBadCrc);
}

TEST(MessageView, YieldsEachMessageWithItsChannelInLogTimeOrder) {
  TempDir dir;
  const std::string path = dir.file("a.mcap");
  write_sample(path, small_uncompressed_chunks(), 60);
  McapReader reader(path);
  MessageView view = reader.messages();
  Timestamp previous = 0;
  std::size_t n = 0;
  for (MessageView::Iterator it = view.begin(); it != view.end(); ++it) {
    const ChannelMessage m = *it;
    EXPECT_EQ(m.channel.id, m.message.channel_id);
    EXPECT_GE(m.message.log_time, previous);
    previous = m.message.log_time;
    ++n;
  }
  EXPECT_EQ(n, 60u);
  EXPECT_TRUE(view.begin() == view.end());
}

}  // namespace
}  // namespace usv::bag
