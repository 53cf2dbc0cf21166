#include <stdexcept>

#include "byte_io.hpp"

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

void encode_schema(ByteWriter& w, const Schema& s) {
  const std::size_t at = w.begin_record(Opcode::kSchema);
  w.u16(s.id);
  w.string(s.name);
  w.string(s.encoding);
  w.u32(static_cast<std::uint32_t>(s.data.size()));
  w.bytes(s.data.data(), s.data.size());
  w.end_record(at);
}

void encode_channel(ByteWriter& w, const Channel& c) {
  const std::size_t at = w.begin_record(Opcode::kChannel);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.string(c.topic);
  w.string(c.message_encoding);
  w.string_map(c.metadata);
  w.end_record(at);
}

void encode_message(ByteWriter& w, std::uint16_t channel_id, std::uint32_t sequence,
                    Timestamp log_time, Timestamp publish_time, const std::uint8_t* data,
                    std::size_t size) {
  w.u8(static_cast<std::uint8_t>(Opcode::kMessage));
  w.u64(2 + 4 + 8 + 8 + size);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time);
  w.u64(publish_time);
  w.bytes(data, size);
}

void encode_message(ByteWriter& w, const Message& m) {
  encode_message(w, m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(),
                 m.data.size());
}

Schema decode_schema(ByteCursor& c) {
  Schema s;
  s.id = c.u16("id");
  s.name = c.string("name");
  s.encoding = c.string("encoding");
  const std::uint32_t n = c.u32("data");
  s.data = c.bytes("data", n);
  return s;
}

Channel decode_channel(ByteCursor& c) {
  Channel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.string("topic");
  ch.message_encoding = c.string("message_encoding");
  ch.metadata = c.string_map("metadata");
  return ch;
}

Message decode_message_header(ByteCursor& c) {
  Message m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time = c.u64("log_time");
  m.publish_time = c.u64("publish_time");
  return m;
}

ChunkIndex decode_chunk_index(ByteCursor& c) {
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

Statistics decode_statistics(ByteCursor& c) {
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

MetadataIndex decode_metadata_index(ByteCursor& c) {
  MetadataIndex mi;
  mi.offset = c.u64("offset");
  mi.length = c.u64("length");
  mi.name = c.string("name");
  return mi;
}

AttachmentIndex decode_attachment_index(ByteCursor& c) {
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

Metadata decode_metadata(ByteCursor& c) {
  Metadata m;
  m.name = c.string("name");
  m.metadata = c.string_map("metadata");
  return m;
}

}  // namespace detail
}  // namespace usv::bag
