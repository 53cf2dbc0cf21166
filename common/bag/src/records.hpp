#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "byte_io.hpp"
#include "usv/bag/mcap_io.hpp"
#include "usv/bag/mcap_types.hpp"

// The MCAP codec: one encoder `write(McapOutput&, const R&)` and one parser `parse_r(ByteCursor&)`
// per record type. The writer and the reader only put records in order; the field layout of
// every record lives here. A parser reads a record's content (the bytes after opcode and length)
// and throws McapError (kLengthPastEnd) naming the record and field that does not fit.
namespace usv::bag::detail {

// Records that only the writer and reader handle; the others are in mcap_types.hpp.
struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;         // 0: no summary
  std::uint64_t summary_offset_start = 0;  // 0: no summary offsets
  std::uint32_t summary_crc = 0;           // 0: not computed
};

struct DataEnd {
  std::uint32_t data_section_crc = 0;  // 0: not computed
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  // (log_time, offset of the Message record in the chunk's uncompressed records)
  std::vector<std::pair<Timestamp, std::uint64_t>> records;
};

struct SummaryOffset {
  Opcode group_opcode = Opcode::kSchema;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

// A Message record whose payload stays where it is (the chunk being filled, a decompressed
// chunk, a caller's buffer), so neither encoding nor scanning copies it.
struct MessageRecord {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  Timestamp log_time = 0;
  Timestamp publish_time = 0;
  const std::uint8_t* data = nullptr;
  std::uint64_t data_size = 0;
};

// A Chunk record with its records as stored (compressed), pointed at rather than owned.
struct ChunkRecord {
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  // 0: not computed
  std::string compression;             // "", "lz4" or "zstd"
  const std::uint8_t* records = nullptr;
  std::uint64_t records_size = 0;
  std::uint64_t records_file_offset = 0;  // set by the parser: where `records` starts in the file
};

// "Schema", "Chunk", ...: the specification's name of an opcode, for messages.
const char* record_name(std::uint8_t opcode);

// The 8-byte magic at both ends of the file.
void write_magic(McapOutput& out);

void write(McapOutput& out, const Header& r);
void write(McapOutput& out, const Footer& r);
// A Footer whose summary_crc is the output's CRC since its last reset_crc() (the summary start)
// through the footer's own offset fields, as the specification defines it.
void write_footer_with_summary_crc(McapOutput& out, std::uint64_t summary_start,
                                   std::uint64_t summary_offset_start);
void write(McapOutput& out, const Schema& r);
void write(McapOutput& out, const Channel& r);
void write(McapOutput& out, const MessageRecord& r);
void write(McapOutput& out, const Message& r);
void write(McapOutput& out, const ChunkRecord& r);
void write(McapOutput& out, const MessageIndex& r);
void write(McapOutput& out, const ChunkIndex& r);
// Computes the attachment's CRC over its fields.
void write(McapOutput& out, const Attachment& r);
void write(McapOutput& out, const AttachmentIndex& r);
void write(McapOutput& out, const Statistics& r);
void write(McapOutput& out, const Metadata& r);
void write(McapOutput& out, const MetadataIndex& r);
void write(McapOutput& out, const SummaryOffset& r);
void write(McapOutput& out, const DataEnd& r);

Header parse_header(ByteCursor& c);
Footer parse_footer(ByteCursor& c);
Schema parse_schema(ByteCursor& c);
Channel parse_channel(ByteCursor& c);
// The payload points into the cursor's content.
MessageRecord parse_message(ByteCursor& c);
// The records point into the cursor's content.
ChunkRecord parse_chunk(ByteCursor& c);
MessageIndex parse_message_index(ByteCursor& c);
ChunkIndex parse_chunk_index(ByteCursor& c);
enum class CheckCrc { kNo, kYes };
// With CheckCrc::kYes a non-zero stored CRC must match (McapError kBadCrc naming the attachment).
Attachment parse_attachment(ByteCursor& c, CheckCrc check);
AttachmentIndex parse_attachment_index(ByteCursor& c);
Statistics parse_statistics(ByteCursor& c);
Metadata parse_metadata(ByteCursor& c);
MetadataIndex parse_metadata_index(ByteCursor& c);
SummaryOffset parse_summary_offset(ByteCursor& c);
DataEnd parse_data_end(ByteCursor& c);

Message to_message(const MessageRecord& r);

// The chunk's records decompressed and checked against its uncompressed size and CRC. Throws
// McapError: kUnknownCompression, kMalformed (size above `max_uncompressed`), kDecompression,
// kBadCrc. `record_offset` is the Chunk record's file offset, for the errors.
std::vector<std::uint8_t> decompress_records(const ChunkRecord& chunk,
                                             std::uint64_t max_uncompressed,
                                             const std::string& file, std::uint64_t record_offset);

}  // namespace usv::bag::detail
