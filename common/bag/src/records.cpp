#include <stdexcept>

#include "records.hpp"

#include "compression.hpp"
#include "crc32.hpp"

namespace usv::bag {

McapError::McapError(Kind kind, std::string file, std::uint64_t offset, std::string problem)
    : std::runtime_error(file + ": at byte " + std::to_string(offset) + ": " + problem),
      kind_(kind),
      file_(std::move(file)),
      offset_(offset),
      problem_(std::move(problem)) {}

const char* to_string(McapError::Kind kind) {
  switch (kind) {
    case McapError::Kind::kIo:
      return "io";
    case McapError::Kind::kTooShort:
      return "too_short";
    case McapError::Kind::kBadMagic:
      return "bad_magic";
    case McapError::Kind::kBadCrc:
      return "bad_crc";
    case McapError::Kind::kLengthPastEnd:
      return "length_past_end";
    case McapError::Kind::kUnknownCompression:
      return "unknown_compression";
    case McapError::Kind::kUnexpectedOpcode:
      return "unexpected_opcode";
    case McapError::Kind::kDecompression:
      return "decompression";
    case McapError::Kind::kUnknownChannel:
      return "unknown_channel";
    case McapError::Kind::kMalformed:
      return "malformed";
  }
  return "unknown";
}

std::string_view to_string(Compression compression) {
  switch (compression) {
    case Compression::kNone:
      return "";
    case Compression::kLz4:
      return "lz4";
    case Compression::kZstd:
      return "zstd";
  }
  return "";
}

Compression compression_from_string(std::string_view name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "lz4") return Compression::kLz4;
  if (name == "zstd") return Compression::kZstd;
  throw std::invalid_argument("unknown compression '" + std::string(name) +
                              "' (expected '', 'none', 'lz4' or 'zstd')");
}

namespace detail {
namespace {

// A record's opcode, length and fields, built in memory and written in one call; a large
// trailing field (payload, schema data, chunk records) is written from where it lies, uncopied.
class RecordFields {
 public:
  explicit RecordFields(Opcode op) : w_(bytes_) { w_.begin_record(op); }
  ByteWriter& w() { return w_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

  // `trailer_size`: bytes the caller writes after the tail (the attachment's CRC).
  void write(McapOutput& out, const std::uint8_t* tail = nullptr, std::uint64_t tail_size = 0,
             std::uint64_t trailer_size = 0) {
    store_le(&bytes_[1], bytes_.size() - kRecordHeaderSize + tail_size + trailer_size, 8);
    out.write(bytes_.data(), bytes_.size());
    if (tail_size > 0) out.write(tail, static_cast<std::size_t>(tail_size));
  }

 private:
  std::vector<std::uint8_t> bytes_;
  ByteWriter w_;
};

constexpr std::size_t kFooterPrefixSize = kRecordHeaderSize + 8 + 8;

std::vector<std::uint8_t> footer_prefix(std::uint64_t summary_start,
                                        std::uint64_t summary_offset_start) {
  std::vector<std::uint8_t> bytes(kFooterPrefixSize);
  bytes[0] = static_cast<std::uint8_t>(Opcode::kFooter);
  // The length is part of what the summary CRC covers, so it is written as it will stay.
  store_le(&bytes[1], 8 + 8 + 4, 8);
  store_le(&bytes[9], summary_start, 8);
  store_le(&bytes[17], summary_offset_start, 8);
  return bytes;
}

void write_u32(McapOutput& out, std::uint32_t v) {
  std::uint8_t bytes[4];
  store_le(bytes, v, 4);
  out.write(bytes, sizeof(bytes));
}

}  // namespace

const char* record_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kHeader:
      return "Header";
    case Opcode::kFooter:
      return "Footer";
    case Opcode::kSchema:
      return "Schema";
    case Opcode::kChannel:
      return "Channel";
    case Opcode::kMessage:
      return "Message";
    case Opcode::kChunk:
      return "Chunk";
    case Opcode::kMessageIndex:
      return "MessageIndex";
    case Opcode::kChunkIndex:
      return "ChunkIndex";
    case Opcode::kAttachment:
      return "Attachment";
    case Opcode::kAttachmentIndex:
      return "AttachmentIndex";
    case Opcode::kStatistics:
      return "Statistics";
    case Opcode::kMetadata:
      return "Metadata";
    case Opcode::kMetadataIndex:
      return "MetadataIndex";
    case Opcode::kSummaryOffset:
      return "SummaryOffset";
    case Opcode::kDataEnd:
      return "DataEnd";
  }
  return "record of unknown opcode";
}

void write_magic(McapOutput& out) { out.write(kMagic, sizeof(kMagic)); }

void write(McapOutput& out, const Header& r) {
  RecordFields f(Opcode::kHeader);
  f.w().string(r.profile);
  f.w().string(r.library);
  f.write(out);
}

void write(McapOutput& out, const Footer& r) {
  const std::vector<std::uint8_t> prefix = footer_prefix(r.summary_start, r.summary_offset_start);
  out.write(prefix.data(), prefix.size());
  write_u32(out, r.summary_crc);
}

void write_footer_with_summary_crc(McapOutput& out, std::uint64_t summary_start,
                                   std::uint64_t summary_offset_start) {
  const std::vector<std::uint8_t> prefix = footer_prefix(summary_start, summary_offset_start);
  out.write(prefix.data(), prefix.size());
  write_u32(out, out.crc());
}

void write(McapOutput& out, const Schema& r) {
  RecordFields f(Opcode::kSchema);
  f.w().u16(r.id);
  f.w().string(r.name);
  f.w().string(r.encoding);
  f.w().u32(static_cast<std::uint32_t>(r.data.size()));
  f.write(out, r.data.data(), r.data.size());
}

void write(McapOutput& out, const Channel& r) {
  RecordFields f(Opcode::kChannel);
  f.w().u16(r.id);
  f.w().u16(r.schema_id);
  f.w().string(r.topic);
  f.w().string(r.message_encoding);
  f.w().string_map(r.metadata);
  f.write(out);
}

void write(McapOutput& out, const MessageRecord& r) {
  // The recorder's hot path: a fixed prefix on the stack, no allocation.
  constexpr std::size_t kFields = 2 + 4 + 8 + 8;
  std::uint8_t prefix[kRecordHeaderSize + kFields];
  prefix[0] = static_cast<std::uint8_t>(Opcode::kMessage);
  store_le(&prefix[1], kFields + r.data_size, 8);
  store_le(&prefix[9], r.channel_id, 2);
  store_le(&prefix[11], r.sequence, 4);
  store_le(&prefix[15], r.log_time, 8);
  store_le(&prefix[23], r.publish_time, 8);
  out.write(prefix, sizeof(prefix));
  out.write(r.data, static_cast<std::size_t>(r.data_size));
}

void write(McapOutput& out, const Message& r) {
  write(out, MessageRecord{r.channel_id, r.sequence, r.log_time, r.publish_time, r.data.data(),
                           r.data.size()});
}

void write(McapOutput& out, const ChunkRecord& r) {
  RecordFields f(Opcode::kChunk);
  f.w().u64(r.message_start_time);
  f.w().u64(r.message_end_time);
  f.w().u64(r.uncompressed_size);
  f.w().u32(r.uncompressed_crc);
  f.w().string(r.compression);
  f.w().u64(r.records_size);
  f.write(out, r.records, r.records_size);
}

void write(McapOutput& out, const MessageIndex& r) {
  RecordFields f(Opcode::kMessageIndex);
  f.w().u16(r.channel_id);
  f.w().u32(static_cast<std::uint32_t>(r.records.size() * 16));
  for (const auto& [log_time, offset] : r.records) {
    f.w().u64(log_time);
    f.w().u64(offset);
  }
  f.write(out);
}

void write(McapOutput& out, const ChunkIndex& r) {
  RecordFields f(Opcode::kChunkIndex);
  f.w().u64(r.message_start_time);
  f.w().u64(r.message_end_time);
  f.w().u64(r.chunk_start_offset);
  f.w().u64(r.chunk_length);
  f.w().u16_u64_map(r.message_index_offsets);
  f.w().u64(r.message_index_length);
  f.w().string(r.compression);
  f.w().u64(r.compressed_size);
  f.w().u64(r.uncompressed_size);
  f.write(out);
}

void write(McapOutput& out, const Attachment& r) {
  RecordFields f(Opcode::kAttachment);
  f.w().u64(r.log_time);
  f.w().u64(r.create_time);
  f.w().string(r.name);
  f.w().string(r.media_type);
  f.w().u64(r.data.size());
  // The CRC covers every field before it: the ones above and the data.
  std::uint32_t crc = crc32_update(kCrc32Init, f.bytes().data() + kRecordHeaderSize,
                                   f.bytes().size() - kRecordHeaderSize);
  crc = crc32_final(crc32_update(crc, r.data.data(), r.data.size()));
  f.write(out, r.data.data(), r.data.size(), 4);
  write_u32(out, crc);
}

void write(McapOutput& out, const AttachmentIndex& r) {
  RecordFields f(Opcode::kAttachmentIndex);
  f.w().u64(r.offset);
  f.w().u64(r.length);
  f.w().u64(r.log_time);
  f.w().u64(r.create_time);
  f.w().u64(r.data_size);
  f.w().string(r.name);
  f.w().string(r.media_type);
  f.write(out);
}

void write(McapOutput& out, const Statistics& r) {
  RecordFields f(Opcode::kStatistics);
  f.w().u64(r.message_count);
  f.w().u16(r.schema_count);
  f.w().u32(r.channel_count);
  f.w().u32(r.attachment_count);
  f.w().u32(r.metadata_count);
  f.w().u32(r.chunk_count);
  f.w().u64(r.message_start_time);
  f.w().u64(r.message_end_time);
  f.w().u16_u64_map(r.channel_message_counts);
  f.write(out);
}

void write(McapOutput& out, const Metadata& r) {
  RecordFields f(Opcode::kMetadata);
  f.w().string(r.name);
  f.w().string_map(r.metadata);
  f.write(out);
}

void write(McapOutput& out, const MetadataIndex& r) {
  RecordFields f(Opcode::kMetadataIndex);
  f.w().u64(r.offset);
  f.w().u64(r.length);
  f.w().string(r.name);
  f.write(out);
}

void write(McapOutput& out, const SummaryOffset& r) {
  RecordFields f(Opcode::kSummaryOffset);
  f.w().u8(static_cast<std::uint8_t>(r.group_opcode));
  f.w().u64(r.group_start);
  f.w().u64(r.group_length);
  f.write(out);
}

void write(McapOutput& out, const DataEnd& r) {
  RecordFields f(Opcode::kDataEnd);
  f.w().u32(r.data_section_crc);
  f.write(out);
}

Header parse_header(ByteCursor& c) {
  Header h;
  h.profile = c.string("profile");
  h.library = c.string("library");
  return h;
}

Footer parse_footer(ByteCursor& c) {
  Footer f;
  f.summary_start = c.u64("summary_start");
  f.summary_offset_start = c.u64("summary_offset_start");
  f.summary_crc = c.u32("summary_crc");
  return f;
}

Schema parse_schema(ByteCursor& c) {
  Schema s;
  s.id = c.u16("id");
  s.name = c.string("name");
  s.encoding = c.string("encoding");
  const std::uint32_t n = c.u32("data");
  s.data = c.bytes("data", n);
  return s;
}

Channel parse_channel(ByteCursor& c) {
  Channel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.string("topic");
  ch.message_encoding = c.string("message_encoding");
  ch.metadata = c.string_map("metadata");
  return ch;
}

MessageRecord parse_message(ByteCursor& c) {
  MessageRecord m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time = c.u64("log_time");
  m.publish_time = c.u64("publish_time");
  m.data_size = c.remaining();
  m.data = c.skip("data", m.data_size);
  return m;
}

ChunkRecord parse_chunk(ByteCursor& c) {
  ChunkRecord r;
  r.message_start_time = c.u64("message_start_time");
  r.message_end_time = c.u64("message_end_time");
  r.uncompressed_size = c.u64("uncompressed_size");
  r.uncompressed_crc = c.u32("uncompressed_crc");
  r.compression = c.string("compression");
  r.records_size = c.u64("records");
  r.records_file_offset = c.file_offset();
  r.records = c.skip("records", r.records_size);
  return r;
}

MessageIndex parse_message_index(ByteCursor& c) {
  MessageIndex r;
  r.channel_id = c.u16("channel_id");
  const std::uint32_t n = c.u32("records");
  const std::uint64_t at = c.file_offset();
  ByteCursor entries(c.skip("records", n), n, c.file(), at, "MessageIndex");
  while (entries.remaining() > 0) {
    const Timestamp log_time = entries.u64("records");
    r.records.emplace_back(log_time, entries.u64("records"));
  }
  return r;
}

ChunkIndex parse_chunk_index(ByteCursor& c) {
  ChunkIndex ci;
  ci.message_start_time = c.u64("message_start_time");
  ci.message_end_time = c.u64("message_end_time");
  ci.chunk_start_offset = c.u64("chunk_start_offset");
  ci.chunk_length = c.u64("chunk_length");
  ci.message_index_offsets = c.u16_u64_map("message_index_offsets");
  ci.message_index_length = c.u64("message_index_length");
  ci.compression = c.string("compression");
  ci.compressed_size = c.u64("compressed_size");
  ci.uncompressed_size = c.u64("uncompressed_size");
  return ci;
}

Attachment parse_attachment(ByteCursor& c, CheckCrc check) {
  Attachment a;
  a.log_time = c.u64("log_time");
  a.create_time = c.u64("create_time");
  a.name = c.string("name");
  a.media_type = c.string("media_type");
  const std::uint64_t n = c.u64("data");
  a.data = c.bytes("data", n);
  const std::uint64_t covered = c.position();
  const std::uint32_t stored = c.u32("crc");
  if (check == CheckCrc::kYes && stored != 0) {
    const std::uint32_t actual = crc32(c.begin(), covered);
    if (actual != stored) {
      throw McapError(McapError::Kind::kBadCrc, c.file(), c.base_offset() - kRecordHeaderSize,
                      "attachment '" + a.name + "' CRC mismatch: stored " +
                          std::to_string(stored) + ", computed " + std::to_string(actual));
    }
  }
  return a;
}

AttachmentIndex parse_attachment_index(ByteCursor& c) {
  AttachmentIndex ai;
  ai.offset = c.u64("offset");
  ai.length = c.u64("length");
  ai.log_time = c.u64("log_time");
  ai.create_time = c.u64("create_time");
  ai.data_size = c.u64("data_size");
  ai.name = c.string("name");
  ai.media_type = c.string("media_type");
  return ai;
}

Statistics parse_statistics(ByteCursor& c) {
  Statistics s;
  s.message_count = c.u64("message_count");
  s.schema_count = c.u16("schema_count");
  s.channel_count = c.u32("channel_count");
  s.attachment_count = c.u32("attachment_count");
  s.metadata_count = c.u32("metadata_count");
  s.chunk_count = c.u32("chunk_count");
  s.message_start_time = c.u64("message_start_time");
  s.message_end_time = c.u64("message_end_time");
  s.channel_message_counts = c.u16_u64_map("channel_message_counts");
  return s;
}

Metadata parse_metadata(ByteCursor& c) {
  Metadata m;
  m.name = c.string("name");
  m.metadata = c.string_map("metadata");
  return m;
}

MetadataIndex parse_metadata_index(ByteCursor& c) {
  MetadataIndex mi;
  mi.offset = c.u64("offset");
  mi.length = c.u64("length");
  mi.name = c.string("name");
  return mi;
}

SummaryOffset parse_summary_offset(ByteCursor& c) {
  SummaryOffset r;
  r.group_opcode = static_cast<Opcode>(c.u8("group_opcode"));
  r.group_start = c.u64("group_start");
  r.group_length = c.u64("group_length");
  return r;
}

DataEnd parse_data_end(ByteCursor& c) { return DataEnd{c.u32("data_section_crc")}; }

Message to_message(const MessageRecord& r) {
  Message m;
  m.channel_id = r.channel_id;
  m.sequence = r.sequence;
  m.log_time = r.log_time;
  m.publish_time = r.publish_time;
  m.data.assign(r.data, r.data + r.data_size);
  return m;
}

std::vector<std::uint8_t> decompress_records(const ChunkRecord& chunk,
                                             std::uint64_t max_uncompressed,
                                             const std::string& file,
                                             std::uint64_t record_offset) {
  const std::uint64_t content_offset = record_offset + kRecordHeaderSize;
  if (chunk.compression != "" && chunk.compression != "zstd" && chunk.compression != "lz4") {
    throw McapError(McapError::Kind::kUnknownCompression, file, content_offset,
                    "unknown chunk compression '" + chunk.compression +
                        "' (expected '', 'lz4' or 'zstd')");
  }
  if (chunk.uncompressed_size > max_uncompressed) {
    throw McapError(McapError::Kind::kMalformed, file, content_offset,
                    "chunk claims " + std::to_string(chunk.uncompressed_size) +
                        " uncompressed bytes, over the reader's limit of " +
                        std::to_string(max_uncompressed));
  }
  std::vector<std::uint8_t> records =
      decompress(chunk.compression, chunk.records, chunk.records_size, chunk.uncompressed_size,
                 file, chunk.records_file_offset);
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t actual = crc32(records.data(), records.size());
    if (actual != chunk.uncompressed_crc) {
      throw McapError(McapError::Kind::kBadCrc, file, record_offset,
                      "chunk uncompressed CRC mismatch: stored " +
                          std::to_string(chunk.uncompressed_crc) + ", computed " +
                          std::to_string(actual));
    }
  }
  return records;
}

}  // namespace detail
}  // namespace usv::bag
