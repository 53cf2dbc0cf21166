#include "usv/bag/mcap_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <queue>

#include "compression.hpp"
#include "crc32.hpp"
#include "records.hpp"
#include "usv/bag/mcap_error.hpp"

namespace usv::bag {

using detail::ByteCursor;
using detail::kRecordHeaderSize;
using Kind = McapError::Kind;

struct McapReader::Slot {
  bool is_chunk = true;  // otherwise a Message record outside any chunk
  std::uint64_t offset = 0;
  std::uint64_t length = 0;  // whole record
  Timestamp start = 0;
  Timestamp end = 0;
  std::set<std::uint16_t> channels;  // empty: not known
};

namespace {

std::string hex(unsigned v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x";
  s += digits[(v >> 4) & 0xF];
  s += digits[v & 0xF];
  return s;
}

void read_exact(int fd, const std::string& path, std::uint64_t offset, std::uint8_t* out,
                std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd, out + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw McapError(Kind::kIo, path, offset + done,
                      std::string("read failed: ") + std::strerror(errno));
    }
    if (n == 0) throw McapError(Kind::kIo, path, offset + done, "unexpected end of file");
    done += static_cast<std::size_t>(n);
  }
}

std::vector<std::uint8_t> read_vector(int fd, const std::string& path, std::uint64_t offset,
                                      std::size_t size) {
  std::vector<std::uint8_t> v(size);
  read_exact(fd, path, offset, v.data(), size);
  return v;
}

// A Chunk record's fields, with its records decompressed and CRC-checked.
struct DecodedChunk {
  Timestamp start = 0;
  Timestamp end = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::vector<std::uint8_t> records;
  std::uint64_t records_file_offset = 0;
};

DecodedChunk decode_chunk(const std::uint8_t* content, std::size_t size,
                          std::uint64_t content_offset, const std::string& path,
                          std::uint64_t max_uncompressed) {
  ByteCursor c(content, size, path, content_offset, "Chunk");
  DecodedChunk chunk;
  chunk.start = c.u64("message_start_time");
  chunk.end = c.u64("message_end_time");
  const std::uint64_t uncompressed_size = c.u64("uncompressed_size");
  const std::uint32_t crc = c.u32("uncompressed_crc");
  chunk.compression = c.string("compression");
  chunk.compressed_size = c.u64("records");
  chunk.records_file_offset = c.file_offset();
  const std::uint8_t* records = c.skip("records", chunk.compressed_size);
  if (chunk.compression != "" && chunk.compression != "zstd" && chunk.compression != "lz4") {
    throw McapError(Kind::kUnknownCompression, path, content_offset,
                    "unknown chunk compression '" + chunk.compression + "'");
  }
  if (uncompressed_size > max_uncompressed) {
    throw McapError(Kind::kMalformed, path, content_offset,
                    "chunk claims " + std::to_string(uncompressed_size) +
                        " uncompressed bytes, over the reader's limit of " +
                        std::to_string(max_uncompressed));
  }
  chunk.records = detail::decompress(chunk.compression, records, chunk.compressed_size,
                                     uncompressed_size, path, chunk.records_file_offset);
  if (crc != 0) {
    const std::uint32_t actual = detail::crc32(chunk.records.data(), chunk.records.size());
    if (actual != crc) {
      throw McapError(Kind::kBadCrc, path, content_offset - kRecordHeaderSize,
                      "chunk uncompressed CRC mismatch: stored " + std::to_string(crc) +
                          ", computed " + std::to_string(actual));
    }
  }
  return chunk;
}

// Calls on_record(opcode, cursor over content, offset in the uncompressed records) for every
// record of a decompressed chunk.
template <typename F>
void for_each_chunk_record(const DecodedChunk& chunk, const std::string& path, F&& on_record) {
  const std::vector<std::uint8_t>& r = chunk.records;
  std::size_t pos = 0;
  while (pos < r.size()) {
    if (r.size() - pos < kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path, chunk.records_file_offset,
                      "record header at uncompressed offset " + std::to_string(pos) +
                          " runs past the chunk's end");
    }
    const std::uint8_t op = r[pos];
    const std::uint64_t len = detail::load_le(&r[pos + 1], 8);
    if (len > r.size() - pos - kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path, chunk.records_file_offset,
                      "record (opcode " + hex(op) + ") at uncompressed offset " +
                          std::to_string(pos) + " claims " + std::to_string(len) +
                          " bytes, past the chunk's end");
    }
    // Offsets inside a chunk are not file offsets; errors name the chunk's records field.
    ByteCursor c(
        &r[pos + kRecordHeaderSize], len, path, chunk.records_file_offset,
        op == static_cast<std::uint8_t>(Opcode::kMessage) ? "Message in chunk" : "record in chunk");
    on_record(op, c, pos);
    pos += kRecordHeaderSize + len;
  }
}

}  // namespace

McapReader::McapReader(const std::string& path, ReaderOptions options)
    : path_(path), options_(options) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    throw McapError(Kind::kIo, path, 0, std::string("cannot open: ") + std::strerror(errno));
  }
  try {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
      throw McapError(Kind::kIo, path, 0, std::string("cannot stat: ") + std::strerror(errno));
    }
    const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
    report_.file_size = size;

    std::uint8_t head[8] = {};
    const std::size_t head_n = static_cast<std::size_t>(std::min<std::uint64_t>(size, 8));
    read_exact(fd_, path, 0, head, head_n);
    if (std::memcmp(head, detail::kMagic, head_n) != 0) {
      throw McapError(Kind::kBadMagic, path, 0, "not an MCAP file (wrong leading magic)");
    }
    if (size < 8 + kRecordHeaderSize) {
      throw McapError(Kind::kTooShort, path, size,
                      "file holds " + std::to_string(size) + " bytes, too short for a Header");
    }

    const std::uint64_t tail_size = detail::kFooterRecordSize + 8;
    if (size >= 8 + tail_size) {
      const std::uint64_t footer_offset = size - tail_size;
      std::vector<std::uint8_t> tail = read_vector(fd_, path, footer_offset, tail_size);
      const bool magic_ok = std::memcmp(&tail[detail::kFooterRecordSize], detail::kMagic, 8) == 0;
      const bool footer_ok = tail[0] == static_cast<std::uint8_t>(Opcode::kFooter) &&
                             detail::load_le(&tail[1], 8) == 20;
      if (magic_ok && footer_ok) {
        report_.complete = true;
        const std::uint64_t summary_start = detail::load_le(&tail[9], 8);
        const std::uint32_t summary_crc = static_cast<std::uint32_t>(detail::load_le(&tail[25], 4));
        if (summary_start != 0 && !options_.force_linear_scan) {
          if (summary_start < 8 + kRecordHeaderSize || summary_start > footer_offset) {
            throw McapError(Kind::kLengthPastEnd, path, footer_offset + 9,
                            "footer summary_start " + std::to_string(summary_start) +
                                " lies outside the file's summary area");
          }
          std::vector<std::uint8_t> summary =
              read_vector(fd_, path, summary_start, footer_offset - summary_start);
          if (summary_crc != 0) {
            std::uint32_t state =
                detail::crc32_update(detail::kCrc32Init, summary.data(), summary.size());
            state = detail::crc32_update(state, tail.data(), 1 + 8 + 8 + 8);
            const std::uint32_t actual = detail::crc32_final(state);
            if (actual != summary_crc) {
              throw McapError(Kind::kBadCrc, path, summary_start,
                              "summary CRC mismatch: stored " + std::to_string(summary_crc) +
                                  ", computed " + std::to_string(actual));
            }
          }
          open_with_summary(footer_offset, summary_start, summary);
          return;
        }
      }
    }
    scan_linear();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

McapReader::~McapReader() {
  if (fd_ >= 0) ::close(fd_);
}

void McapReader::read_header_record() {
  std::uint8_t h[kRecordHeaderSize];
  read_exact(fd_, path_, 8, h, kRecordHeaderSize);
  if (h[0] != static_cast<std::uint8_t>(Opcode::kHeader)) {
    throw McapError(Kind::kUnexpectedOpcode, path_, 8,
                    "first record has opcode " + hex(h[0]) + ", expected Header (0x01)");
  }
  const std::uint64_t len = detail::load_le(&h[1], 8);
  if (len > report_.file_size - 8 - kRecordHeaderSize) {
    throw McapError(Kind::kLengthPastEnd, path_, 8,
                    "Header record claims " + std::to_string(len) + " bytes, past end of file");
  }
  std::vector<std::uint8_t> content = read_vector(fd_, path_, 8 + kRecordHeaderSize, len);
  ByteCursor c(content.data(), content.size(), path_, 8 + kRecordHeaderSize, "Header");
  profile_ = c.string("profile");
  library_ = c.string("library");
}

void McapReader::open_with_summary(std::uint64_t footer_offset, std::uint64_t summary_start,
                                   const std::vector<std::uint8_t>& s) {
  report_.summary_present = true;
  read_header_record();

  std::size_t pos = 0;
  while (pos < s.size()) {
    const std::uint64_t at = summary_start + pos;
    if (s.size() - pos < kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path_, at, "summary record header runs into footer");
    }
    const std::uint8_t op = s[pos];
    const std::uint64_t len = detail::load_le(&s[pos + 1], 8);
    if (len > s.size() - pos - kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path_, at,
                      "summary record (opcode " + hex(op) + ") claims " + std::to_string(len) +
                          " bytes, past the footer");
    }
    ByteCursor c(&s[pos + kRecordHeaderSize], len, path_, at + kRecordHeaderSize, "summary");
    switch (static_cast<Opcode>(op)) {
      case Opcode::kSchema: {
        Schema schema = detail::parse_schema(c);
        if (schema.id != 0) schemas_[schema.id] = std::move(schema);
        break;
      }
      case Opcode::kChannel: {
        Channel channel = detail::parse_channel(c);
        channels_[channel.id] = std::move(channel);
        break;
      }
      case Opcode::kChunkIndex:
        chunk_indexes_.push_back(detail::parse_chunk_index(c));
        break;
      case Opcode::kStatistics:
        statistics_ = detail::parse_statistics(c);
        break;
      case Opcode::kMetadataIndex:
        metadata_indexes_.push_back(detail::parse_metadata_index(c));
        break;
      case Opcode::kAttachmentIndex:
        attachment_indexes_.push_back(detail::parse_attachment_index(c));
        break;
      default:
        break;  // SummaryOffset, and opcodes from newer writers: skipped as the spec asks
    }
    pos += kRecordHeaderSize + len;
  }

  // Messages written outside chunks are not indexed; only a linear scan finds them.
  if (chunk_indexes_.empty() && statistics_ && statistics_->message_count > 0) {
    chunk_indexes_.clear();
    metadata_indexes_.clear();
    attachment_indexes_.clear();
    report_.summary_present = false;
    scan_linear();
    return;
  }

  for (const ChunkIndex& ci : chunk_indexes_) {
    if (ci.chunk_start_offset < 8 || ci.chunk_length < kRecordHeaderSize ||
        ci.chunk_start_offset > footer_offset ||
        ci.chunk_length > footer_offset - ci.chunk_start_offset) {
      throw McapError(Kind::kLengthPastEnd, path_, ci.chunk_start_offset,
                      "chunk index points at " + std::to_string(ci.chunk_length) +
                          " bytes past the data section");
    }
    auto slot = std::make_unique<Slot>();
    slot->offset = ci.chunk_start_offset;
    slot->length = ci.chunk_length;
    slot->start = ci.message_start_time;
    slot->end = ci.message_end_time;
    for (const auto& [id, offset] : ci.message_index_offsets) slot->channels.insert(id);
    slots_.push_back(std::move(slot));
  }
  std::sort(slots_.begin(), slots_.end(),
            [](const auto& a, const auto& b) { return a->offset < b->offset; });
  if (options_.verify_data_crc) verify_data_section_crc(summary_start);
}

void McapReader::verify_data_section_crc(std::uint64_t summary_start) {
  constexpr std::uint64_t kDataEndSize = kRecordHeaderSize + 4;
  if (summary_start < 8 + kDataEndSize) return;
  const std::uint64_t data_end = summary_start - kDataEndSize;
  std::uint8_t rec[kDataEndSize];
  read_exact(fd_, path_, data_end, rec, kDataEndSize);
  // A DataEnd extended by a newer writer is not where we look; its CRC then goes unchecked.
  if (rec[0] != static_cast<std::uint8_t>(Opcode::kDataEnd) || detail::load_le(&rec[1], 8) != 4) {
    return;
  }
  const std::uint32_t stored = static_cast<std::uint32_t>(detail::load_le(&rec[9], 4));
  if (stored == 0) return;
  std::vector<std::uint8_t> block(1 << 20);
  std::uint32_t state = detail::kCrc32Init;
  for (std::uint64_t at = 0; at < data_end;) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(block.size(), data_end - at));
    read_exact(fd_, path_, at, block.data(), n);
    state = detail::crc32_update(state, block.data(), n);
    at += n;
  }
  const std::uint32_t actual = detail::crc32_final(state);
  if (actual != stored) {
    throw McapError(Kind::kBadCrc, path_, data_end,
                    "data section CRC mismatch: stored " + std::to_string(stored) + ", computed " +
                        std::to_string(actual));
  }
  report_.data_crc_checked = 1;
}

void McapReader::scan_linear() {
  const std::uint64_t size = report_.file_size;
  std::uint64_t pos = 8;
  std::uint32_t crc_state = detail::crc32_update(detail::kCrc32Init, detail::kMagic, 8);
  bool seen_header = false;
  Statistics stats;
  std::vector<std::uint8_t> content;

  auto stop_truncated = [&](std::string reason) {
    report_.unreadable_bytes = size - pos;
    report_.stop_reason = std::move(reason);
  };

  while (true) {
    if (size - pos < kRecordHeaderSize) {
      if (pos != size) {
        stop_truncated("record header at byte " + std::to_string(pos) + " is cut off");
      } else {
        report_.stop_reason = "file ends after its last complete record, without a footer";
      }
      break;
    }
    std::uint8_t h[kRecordHeaderSize];
    read_exact(fd_, path_, pos, h, kRecordHeaderSize);
    const std::uint8_t op = h[0];
    const std::uint64_t len = detail::load_le(&h[1], 8);
    // A file extended by a crash but never written holds zeros; opcode 0 is not defined.
    if (op == 0 && !report_.complete) {
      stop_truncated("zero-filled tail from byte " + std::to_string(pos));
      break;
    }
    if (len > size - pos - kRecordHeaderSize) {
      if (report_.complete) {
        throw McapError(Kind::kLengthPastEnd, path_, pos,
                        "record (opcode " + hex(op) + ") claims " + std::to_string(len) +
                            " bytes, past the end of the file");
      }
      stop_truncated("record (opcode " + hex(op) + ") at byte " + std::to_string(pos) + " needs " +
                     std::to_string(len) + " bytes, only " +
                     std::to_string(size - pos - kRecordHeaderSize) + " remain");
      break;
    }
    if (!seen_header && op != static_cast<std::uint8_t>(Opcode::kHeader)) {
      throw McapError(Kind::kUnexpectedOpcode, path_, pos,
                      "first record has opcode " + hex(op) + ", expected Header (0x01)");
    }
    content.resize(len);
    read_exact(fd_, path_, pos + kRecordHeaderSize, content.data(), len);
    const std::uint64_t content_at = pos + kRecordHeaderSize;
    ByteCursor c(content.data(), content.size(), path_, content_at, "record");
    bool stop = false;
    switch (static_cast<Opcode>(op)) {
      case Opcode::kHeader:
        if (!seen_header) {
          profile_ = c.string("profile");
          library_ = c.string("library");
          seen_header = true;
        }
        break;
      case Opcode::kSchema: {
        Schema schema = detail::parse_schema(c);
        if (schema.id != 0) schemas_[schema.id] = std::move(schema);
        break;
      }
      case Opcode::kChannel: {
        Channel channel = detail::parse_channel(c);
        channels_[channel.id] = std::move(channel);
        break;
      }
      case Opcode::kMessage: {
        const detail::MessageRecord m = detail::parse_message(c);
        auto slot = std::make_unique<Slot>();
        slot->is_chunk = false;
        slot->offset = pos;
        slot->length = kRecordHeaderSize + len;
        slot->start = slot->end = m.log_time;
        slot->channels.insert(m.channel_id);
        slots_.push_back(std::move(slot));
        if (stats.message_count == 0 || m.log_time < stats.message_start_time) {
          stats.message_start_time = m.log_time;
        }
        stats.message_end_time = std::max(stats.message_end_time, m.log_time);
        ++stats.message_count;
        ++stats.channel_message_counts[m.channel_id];
        break;
      }
      case Opcode::kChunk: {
        const DecodedChunk chunk = decode_chunk(content.data(), content.size(), content_at, path_,
                                                options_.max_chunk_uncompressed_size);
        auto slot = std::make_unique<Slot>();
        slot->offset = pos;
        slot->length = kRecordHeaderSize + len;
        slot->start = chunk.start;
        slot->end = chunk.end;
        for_each_chunk_record(chunk, path_, [&](std::uint8_t rop, ByteCursor& rc, std::size_t) {
          if (rop == static_cast<std::uint8_t>(Opcode::kSchema)) {
            Schema schema = detail::parse_schema(rc);
            if (schema.id != 0) schemas_[schema.id] = std::move(schema);
          } else if (rop == static_cast<std::uint8_t>(Opcode::kChannel)) {
            Channel channel = detail::parse_channel(rc);
            channels_[channel.id] = std::move(channel);
          } else if (rop == static_cast<std::uint8_t>(Opcode::kMessage)) {
            const detail::MessageRecord m = detail::parse_message(rc);
            slot->channels.insert(m.channel_id);
            if (stats.message_count == 0 || m.log_time < stats.message_start_time) {
              stats.message_start_time = m.log_time;
            }
            stats.message_end_time = std::max(stats.message_end_time, m.log_time);
            ++stats.message_count;
            ++stats.channel_message_counts[m.channel_id];
          }
        });
        ChunkIndex ci;
        ci.message_start_time = chunk.start;
        ci.message_end_time = chunk.end;
        ci.chunk_start_offset = pos;
        ci.chunk_length = kRecordHeaderSize + len;
        ci.compression = chunk.compression;
        ci.compressed_size = chunk.compressed_size;
        ci.uncompressed_size = chunk.records.size();
        chunk_indexes_.push_back(std::move(ci));
        ++stats.chunk_count;
        slots_.push_back(std::move(slot));
        break;
      }
      case Opcode::kMetadata: {
        Metadata m = detail::parse_metadata(c);
        metadata_indexes_.push_back({pos, kRecordHeaderSize + len, m.name});
        ++stats.metadata_count;
        break;
      }
      case Opcode::kAttachment: {
        AttachmentIndex ai;
        ai.offset = pos;
        ai.length = kRecordHeaderSize + len;
        ai.log_time = c.u64("log_time");
        ai.create_time = c.u64("create_time");
        ai.name = c.string("name");
        ai.media_type = c.string("media_type");
        ai.data_size = c.u64("data");
        attachment_indexes_.push_back(std::move(ai));
        ++stats.attachment_count;
        break;
      }
      case Opcode::kDataEnd: {
        const std::uint32_t stored = c.u32("data_section_crc");
        const std::uint32_t actual = detail::crc32_final(crc_state);
        if (stored != 0) {
          if (stored != actual) {
            throw McapError(Kind::kBadCrc, path_, pos,
                            "data section CRC mismatch: stored " + std::to_string(stored) +
                                ", computed " + std::to_string(actual));
          }
          report_.data_crc_checked = 1;
        }
        stop = true;
        break;
      }
      case Opcode::kFooter:
        stop = true;
        break;
      default:
        break;  // MessageIndex (not needed when scanning) and unknown opcodes are skipped
    }
    if (stop) break;
    crc_state = detail::crc32_update(crc_state, h, kRecordHeaderSize);
    crc_state = detail::crc32_update(crc_state, content.data(), content.size());
    pos += kRecordHeaderSize + len;
  }
  if (!seen_header) {
    throw McapError(Kind::kTooShort, path_, 8, "file ends before its Header record is complete");
  }
  stats.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats.channel_count = static_cast<std::uint32_t>(channels_.size());
  statistics_ = stats;
}

std::vector<Message> McapReader::load_slot(const Slot& slot) {
  std::vector<std::uint8_t> record = read_vector(fd_, path_, slot.offset, slot.length);
  const std::uint8_t expected =
      static_cast<std::uint8_t>(slot.is_chunk ? Opcode::kChunk : Opcode::kMessage);
  if (record[0] != expected) {
    throw McapError(Kind::kUnexpectedOpcode, path_, slot.offset,
                    "expected opcode " + hex(expected) + " here, found " + hex(record[0]));
  }
  const std::uint64_t len = detail::load_le(&record[1], 8);
  if (len != slot.length - kRecordHeaderSize) {
    throw McapError(Kind::kLengthPastEnd, path_, slot.offset,
                    "record claims " + std::to_string(len) + " bytes, its index says " +
                        std::to_string(slot.length - kRecordHeaderSize));
  }
  const std::uint64_t content_at = slot.offset + kRecordHeaderSize;
  std::vector<Message> out;
  auto take = [&](ByteCursor& c, std::uint64_t error_offset) {
    Message m = detail::to_message(detail::parse_message(c));
    if (channels_.count(m.channel_id) == 0) {
      throw McapError(Kind::kUnknownChannel, path_, error_offset,
                      "message names channel " + std::to_string(m.channel_id) +
                          ", defined nowhere in the file");
    }
    out.push_back(std::move(m));
  };
  if (!slot.is_chunk) {
    ByteCursor c(&record[kRecordHeaderSize], len, path_, content_at, "Message");
    take(c, slot.offset);
    return out;
  }
  const DecodedChunk chunk = decode_chunk(&record[kRecordHeaderSize], len, content_at, path_,
                                          options_.max_chunk_uncompressed_size);
  for_each_chunk_record(chunk, path_, [&](std::uint8_t op, ByteCursor& c, std::size_t) {
    switch (static_cast<Opcode>(op)) {
      case Opcode::kMessage:
        take(c, chunk.records_file_offset);
        break;
      case Opcode::kSchema: {
        Schema schema = detail::parse_schema(c);
        if (schema.id != 0 && schemas_.count(schema.id) == 0)
          schemas_[schema.id] = std::move(schema);
        break;
      }
      case Opcode::kChannel: {
        Channel channel = detail::parse_channel(c);
        if (channels_.count(channel.id) == 0) channels_[channel.id] = std::move(channel);
        break;
      }
      default:
        break;
    }
  });
  return out;
}

void McapReader::for_each_message(
    const MessageFilter& filter, ReadOrder order,
    const std::function<void(const Channel&, const Message&)>& on_message) {
  std::set<std::uint16_t> wanted;
  if (!filter.topics.empty()) {
    for (const auto& [id, channel] : channels_) {
      if (filter.topics.count(channel.topic) != 0) wanted.insert(id);
    }
    if (wanted.empty()) return;
  }
  auto message_passes = [&](const Message& m) {
    if (m.log_time < filter.start_time || m.log_time > filter.end_time) return false;
    return wanted.empty() || wanted.count(m.channel_id) != 0;
  };
  std::vector<const Slot*> candidates;
  for (const auto& slot : slots_) {
    if (slot->end < filter.start_time || slot->start > filter.end_time) continue;
    if (!wanted.empty() && !slot->channels.empty()) {
      const bool overlap = std::any_of(slot->channels.begin(), slot->channels.end(),
                                       [&](std::uint16_t id) { return wanted.count(id) != 0; });
      if (!overlap) continue;
    }
    candidates.push_back(slot.get());
  }
  // The channel can be missing from channels_ only if load_slot threw already.
  auto deliver = [&](const Message& m) { on_message(channels_.at(m.channel_id), m); };

  if (order == ReadOrder::kFile) {
    for (const Slot* slot : candidates) {
      for (const Message& m : load_slot(*slot)) {
        if (message_passes(m)) deliver(m);
      }
    }
    return;
  }

  // Merge by log time, loading a chunk only once no loaded message can precede its start: memory
  // stays at the chunks whose time ranges overlap.
  std::stable_sort(candidates.begin(), candidates.end(), [](const Slot* a, const Slot* b) {
    return a->start != b->start ? a->start < b->start : a->offset < b->offset;
  });
  struct Entry {
    Timestamp time;
    std::uint64_t slot_offset;
    std::size_t index;
    Message message;
  };
  auto later = [](const Entry& a, const Entry& b) {
    if (a.time != b.time) return a.time > b.time;
    if (a.slot_offset != b.slot_offset) return a.slot_offset > b.slot_offset;
    return a.index > b.index;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> heap(later);
  std::size_t next = 0;
  while (true) {
    while (next < candidates.size() &&
           (heap.empty() || candidates[next]->start <= heap.top().time)) {
      const Slot* slot = candidates[next++];
      std::vector<Message> messages = load_slot(*slot);
      for (std::size_t i = 0; i < messages.size(); ++i) {
        if (!message_passes(messages[i])) continue;
        const Timestamp t = messages[i].log_time;
        heap.push(Entry{t, slot->offset, i, std::move(messages[i])});
      }
    }
    if (heap.empty()) break;
    // priority_queue::top is const; the entry is popped right after, so moving out is safe.
    Entry entry = std::move(const_cast<Entry&>(heap.top()));
    heap.pop();
    deliver(entry.message);
  }
}

std::vector<Message> McapReader::read_messages(const MessageFilter& filter, ReadOrder order) {
  std::vector<Message> out;
  for_each_message(filter, order, [&](const Channel&, const Message& m) { out.push_back(m); });
  return out;
}

std::vector<Metadata> McapReader::read_metadata() {
  std::vector<Metadata> out;
  for (const MetadataIndex& mi : metadata_indexes_) {
    if (mi.length < kRecordHeaderSize || mi.offset > report_.file_size ||
        mi.length > report_.file_size - mi.offset) {
      throw McapError(Kind::kLengthPastEnd, path_, mi.offset,
                      "metadata index points past the end of the file");
    }
    std::vector<std::uint8_t> r = read_vector(fd_, path_, mi.offset, mi.length);
    if (r[0] != static_cast<std::uint8_t>(Opcode::kMetadata)) {
      throw McapError(Kind::kUnexpectedOpcode, path_, mi.offset,
                      "metadata index points at opcode " + hex(r[0]));
    }
    const std::uint64_t len = detail::load_le(&r[1], 8);
    if (len != mi.length - kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path_, mi.offset,
                      "metadata record length disagrees with its index");
    }
    ByteCursor c(&r[kRecordHeaderSize], len, path_, mi.offset + kRecordHeaderSize, "Metadata");
    out.push_back(detail::parse_metadata(c));
  }
  return out;
}

std::vector<Attachment> McapReader::read_attachments() {
  std::vector<Attachment> out;
  for (const AttachmentIndex& ai : attachment_indexes_) {
    if (ai.length < kRecordHeaderSize + 4 || ai.offset > report_.file_size ||
        ai.length > report_.file_size - ai.offset) {
      throw McapError(Kind::kLengthPastEnd, path_, ai.offset,
                      "attachment index points past the end of the file");
    }
    std::vector<std::uint8_t> r = read_vector(fd_, path_, ai.offset, ai.length);
    if (r[0] != static_cast<std::uint8_t>(Opcode::kAttachment)) {
      throw McapError(Kind::kUnexpectedOpcode, path_, ai.offset,
                      "attachment index points at opcode " + hex(r[0]));
    }
    const std::uint64_t len = detail::load_le(&r[1], 8);
    if (len != ai.length - kRecordHeaderSize) {
      throw McapError(Kind::kLengthPastEnd, path_, ai.offset,
                      "attachment record length disagrees with its index");
    }
    ByteCursor c(&r[kRecordHeaderSize], len, path_, ai.offset + kRecordHeaderSize, "Attachment");
    Attachment a;
    a.log_time = c.u64("log_time");
    a.create_time = c.u64("create_time");
    a.name = c.string("name");
    a.media_type = c.string("media_type");
    const std::uint64_t n = c.u64("data");
    a.data = c.bytes("data", n);
    const std::uint64_t crc_at = c.position();
    const std::uint32_t stored = c.u32("crc");
    if (stored != 0) {
      const std::uint32_t actual = detail::crc32(&r[kRecordHeaderSize], crc_at);
      if (actual != stored) {
        throw McapError(Kind::kBadCrc, path_, ai.offset,
                        "attachment '" + a.name + "' CRC mismatch: stored " +
                            std::to_string(stored) + ", computed " + std::to_string(actual));
      }
    }
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace usv::bag
