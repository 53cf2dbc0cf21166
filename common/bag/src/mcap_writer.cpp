#include "usv/bag/mcap_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "byte_io.hpp"
#include "compression.hpp"
#include "crc32.hpp"
#include "usv/bag/mcap_error.hpp"

namespace usv::bag {

using detail::ByteWriter;

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)), data_crc_state_(detail::kCrc32Init) {
  if (options_.chunk_size == 0) throw std::invalid_argument("chunk_size must be positive");
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw McapError(McapError::Kind::kIo, path, 0,
                    std::string("cannot create file: ") + std::strerror(errno));
  }
  write_raw(detail::kMagic, sizeof(detail::kMagic), true);
  scratch_.clear();
  ByteWriter w(scratch_);
  const std::size_t at = w.begin_record(Opcode::kHeader);
  w.string(options_.profile);
  w.string(options_.library);
  w.end_record(at);
  write_raw(scratch_, true);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; callers who care about the error call close() themselves.
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
  }
}

void McapWriter::write_raw(const std::uint8_t* data, std::size_t size, bool data_section) {
  if (size == 0) return;
  if (std::fwrite(data, 1, size, file_) != size) {
    throw McapError(McapError::Kind::kIo, path_, position_,
                    std::string("write failed: ") + std::strerror(errno));
  }
  if (data_section) data_crc_state_ = detail::crc32_update(data_crc_state_, data, size);
  position_ += size;
}

void McapWriter::write_raw(const std::vector<std::uint8_t>& bytes, bool data_section) {
  write_raw(bytes.data(), bytes.size(), data_section);
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::vector<std::uint8_t>& data) {
  while (schemas_.count(next_schema_id_) != 0) ++next_schema_id_;
  Schema s{next_schema_id_, name, encoding, data};
  add_schema(s);
  return s.id;
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& text) {
  return add_schema(name, encoding, std::vector<std::uint8_t>(text.begin(), text.end()));
}

void McapWriter::add_schema(const Schema& schema) {
  if (closed_) throw std::logic_error("add_schema after close");
  if (schema.id == 0) throw std::invalid_argument("schema id 0 is reserved for 'no schema'");
  const auto it = schemas_.find(schema.id);
  if (it != schemas_.end()) {
    const Schema& old = it->second;
    if (old.name == schema.name && old.encoding == schema.encoding && old.data == schema.data) {
      return;
    }
    throw std::invalid_argument("schema id " + std::to_string(schema.id) + " already used");
  }
  schemas_[schema.id] = schema;
  ++statistics_.schema_count;
  std::vector<std::uint8_t> record;
  ByteWriter w(record);
  detail::encode_schema(w, schema);
  append_to_chunk(record);
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const KeyValueMap& metadata) {
  while (channels_.count(next_channel_id_) != 0) ++next_channel_id_;
  Channel c{next_channel_id_, schema_id, topic, message_encoding, metadata};
  add_channel(c);
  return c.id;
}

void McapWriter::add_channel(const Channel& channel) {
  if (closed_) throw std::logic_error("add_channel after close");
  if (channel.schema_id != 0 && schemas_.count(channel.schema_id) == 0) {
    throw std::invalid_argument("channel '" + channel.topic + "' names unknown schema id " +
                                std::to_string(channel.schema_id));
  }
  const auto it = channels_.find(channel.id);
  if (it != channels_.end()) {
    const Channel& old = it->second;
    if (old.schema_id == channel.schema_id && old.topic == channel.topic &&
        old.message_encoding == channel.message_encoding && old.metadata == channel.metadata) {
      return;
    }
    throw std::invalid_argument("channel id " + std::to_string(channel.id) + " already used");
  }
  channels_[channel.id] = channel;
  ++statistics_.channel_count;
  std::vector<std::uint8_t> record;
  ByteWriter w(record);
  detail::encode_channel(w, channel);
  append_to_chunk(record);
}

void McapWriter::append_to_chunk(const std::vector<std::uint8_t>& record) {
  chunk_records_.insert(chunk_records_.end(), record.begin(), record.end());
  if (chunk_records_.size() >= options_.chunk_size) close_chunk();
}

void McapWriter::write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
                       const std::uint8_t* data, std::size_t size) {
  write(channel_id, log_time, publish_time, data, size, next_sequence_[channel_id]);
}

void McapWriter::write(const Message& m) {
  write(m.channel_id, m.log_time, m.publish_time, m.data.data(), m.data.size(), m.sequence);
}

void McapWriter::write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
                       const std::uint8_t* data, std::size_t size, std::uint32_t sequence) {
  if (closed_) throw std::logic_error("write after close");
  if (channels_.count(channel_id) == 0) {
    throw std::invalid_argument("write on unknown channel id " + std::to_string(channel_id));
  }
  next_sequence_[channel_id] = sequence + 1;

  if (!chunk_has_messages_) {
    chunk_start_time_ = log_time;
    chunk_end_time_ = log_time;
    chunk_has_messages_ = true;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  if (statistics_.message_count == 0) {
    statistics_.message_start_time = log_time;
    statistics_.message_end_time = log_time;
  } else {
    statistics_.message_start_time = std::min(statistics_.message_start_time, log_time);
    statistics_.message_end_time = std::max(statistics_.message_end_time, log_time);
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];
  channel_bytes_[channel_id] += size;

  chunk_message_index_[channel_id].emplace_back(log_time, chunk_records_.size());
  ByteWriter w(chunk_records_);
  detail::encode_message(w, channel_id, sequence, log_time, publish_time, data, size);
  if (chunk_records_.size() >= options_.chunk_size) close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_records_.empty()) return;
  const std::uint32_t crc = detail::crc32(chunk_records_.data(), chunk_records_.size());
  const std::string compression(to_string(options_.compression));

  scratch_.clear();
  ByteWriter w(scratch_);
  const std::size_t at = w.begin_record(Opcode::kChunk);
  w.u64(chunk_has_messages_ ? chunk_start_time_ : 0);
  w.u64(chunk_has_messages_ ? chunk_end_time_ : 0);
  w.u64(chunk_records_.size());
  w.u32(crc);
  w.string(compression);
  const std::size_t records_length_at = w.size();
  w.u64(0);
  const std::size_t records_start = w.size();
  detail::compress(options_.compression, options_.compression_level, chunk_records_.data(),
                   chunk_records_.size(), scratch_);
  const std::uint64_t compressed_size = scratch_.size() - records_start;
  for (int i = 0; i < 8; ++i) {
    scratch_[records_length_at + i] = static_cast<std::uint8_t>(compressed_size >> (8 * i));
  }
  w.end_record(at);

  ChunkIndex index;
  index.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  index.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  index.chunk_start_offset = position_;
  index.chunk_length = scratch_.size();
  index.compression = compression;
  index.compressed_size = compressed_size;
  index.uncompressed_size = chunk_records_.size();

  // Message indexes follow the chunk immediately, one per channel with messages in it.
  const std::uint64_t message_index_start = position_ + scratch_.size();
  for (const auto& [channel_id, entries] : chunk_message_index_) {
    index.message_index_offsets[channel_id] = position_ + scratch_.size();
    const std::size_t mat = w.begin_record(Opcode::kMessageIndex);
    w.u16(channel_id);
    w.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, offset] : entries) {
      w.u64(t);
      w.u64(offset);
    }
    w.end_record(mat);
  }
  index.message_index_length = position_ + scratch_.size() - message_index_start;

  write_raw(scratch_, true);
  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;

  chunk_records_.clear();
  chunk_message_index_.clear();
  chunk_has_messages_ = false;

  // Completed chunks must reach the disk so a killed recorder loses only the chunk being filled.
  if (std::fflush(file_) != 0) {
    throw McapError(McapError::Kind::kIo, path_, position_,
                    std::string("flush failed: ") + std::strerror(errno));
  }
  if (options_.sync_each_chunk) ::fsync(fileno(file_));
}

void McapWriter::add_metadata(const Metadata& metadata) {
  if (closed_) throw std::logic_error("add_metadata after close");
  write_metadata_record(metadata);
}

void McapWriter::write_metadata_record(const Metadata& metadata) {
  scratch_.clear();
  ByteWriter w(scratch_);
  const std::size_t at = w.begin_record(Opcode::kMetadata);
  w.string(metadata.name);
  w.string_map(metadata.metadata);
  w.end_record(at);
  metadata_indexes_.push_back({position_, scratch_.size(), metadata.name});
  ++statistics_.metadata_count;
  write_raw(scratch_, true);
}

void McapWriter::add_attachment(const Attachment& attachment) {
  if (closed_) throw std::logic_error("add_attachment after close");
  scratch_.clear();
  ByteWriter w(scratch_);
  const std::size_t at = w.begin_record(Opcode::kAttachment);
  w.u64(attachment.log_time);
  w.u64(attachment.create_time);
  w.string(attachment.name);
  w.string(attachment.media_type);
  w.u64(attachment.data.size());
  w.bytes(attachment.data.data(), attachment.data.size());
  const std::uint32_t crc = detail::crc32(scratch_.data() + at + 8, scratch_.size() - at - 8);
  w.u32(crc);
  w.end_record(at);
  AttachmentIndex index;
  index.offset = position_;
  index.length = scratch_.size();
  index.log_time = attachment.log_time;
  index.create_time = attachment.create_time;
  index.data_size = attachment.data.size();
  index.name = attachment.name;
  index.media_type = attachment.media_type;
  attachment_indexes_.push_back(std::move(index));
  ++statistics_.attachment_count;
  write_raw(scratch_, true);
}

void McapWriter::flush() {
  if (closed_) return;
  close_chunk();
  if (std::fflush(file_) != 0) {
    throw McapError(McapError::Kind::kIo, path_, position_,
                    std::string("flush failed: ") + std::strerror(errno));
  }
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  close_chunk();
  if (!channel_bytes_.empty()) {
    Metadata sizes{std::string(kChannelBytesMetadataName), {}};
    for (const auto& [id, bytes] : channel_bytes_) {
      sizes.metadata[std::to_string(id)] = std::to_string(bytes);
    }
    write_metadata_record(sizes);
  }
  write_summary_and_footer();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) {
    throw McapError(McapError::Kind::kIo, path_, position_,
                    std::string("close failed: ") + std::strerror(errno));
  }
}

void McapWriter::write_summary_and_footer() {
  scratch_.clear();
  ByteWriter w(scratch_);
  const std::size_t at = w.begin_record(Opcode::kDataEnd);
  w.u32(detail::crc32_final(data_crc_state_));
  w.end_record(at);
  write_raw(scratch_, false);

  // The summary is built in memory, grouped by opcode, then written once.
  const std::uint64_t summary_start = position_;
  std::vector<std::uint8_t> summary;
  ByteWriter s(summary);
  struct Group {
    Opcode op;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& emit) {
    const std::size_t begin = summary.size();
    emit();
    if (summary.size() > begin)
      groups.push_back({op, summary_start + begin, summary.size() - begin});
  };
  group(Opcode::kSchema, [&] {
    for (const auto& [id, schema] : schemas_) detail::encode_schema(s, schema);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& [id, channel] : channels_) detail::encode_channel(s, channel);
  });
  group(Opcode::kStatistics, [&] {
    const std::size_t sat = s.begin_record(Opcode::kStatistics);
    s.u64(statistics_.message_count);
    s.u16(statistics_.schema_count);
    s.u32(statistics_.channel_count);
    s.u32(statistics_.attachment_count);
    s.u32(statistics_.metadata_count);
    s.u32(statistics_.chunk_count);
    s.u64(statistics_.message_start_time);
    s.u64(statistics_.message_end_time);
    const std::size_t mat = s.begin_length32();
    for (const auto& [id, count] : statistics_.channel_message_counts) {
      s.u16(id);
      s.u64(count);
    }
    s.end_length32(mat);
    s.end_record(sat);
  });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndex& ci : chunk_indexes_) {
      const std::size_t cat = s.begin_record(Opcode::kChunkIndex);
      s.u64(ci.message_start_time);
      s.u64(ci.message_end_time);
      s.u64(ci.chunk_start_offset);
      s.u64(ci.chunk_length);
      const std::size_t mat = s.begin_length32();
      for (const auto& [id, offset] : ci.message_index_offsets) {
        s.u16(id);
        s.u64(offset);
      }
      s.end_length32(mat);
      s.u64(ci.message_index_length);
      s.string(ci.compression);
      s.u64(ci.compressed_size);
      s.u64(ci.uncompressed_size);
      s.end_record(cat);
    }
  });
  group(Opcode::kMetadataIndex, [&] {
    for (const MetadataIndex& mi : metadata_indexes_) {
      const std::size_t mat = s.begin_record(Opcode::kMetadataIndex);
      s.u64(mi.offset);
      s.u64(mi.length);
      s.string(mi.name);
      s.end_record(mat);
    }
  });
  group(Opcode::kAttachmentIndex, [&] {
    for (const AttachmentIndex& ai : attachment_indexes_) {
      const std::size_t aat = s.begin_record(Opcode::kAttachmentIndex);
      s.u64(ai.offset);
      s.u64(ai.length);
      s.u64(ai.log_time);
      s.u64(ai.create_time);
      s.u64(ai.data_size);
      s.string(ai.name);
      s.string(ai.media_type);
      s.end_record(aat);
    }
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    const std::size_t oat = s.begin_record(Opcode::kSummaryOffset);
    s.u8(static_cast<std::uint8_t>(g.op));
    s.u64(g.start);
    s.u64(g.length);
    s.end_record(oat);
  }
  const bool has_summary = !groups.empty();
  // The footer's CRC covers the summary through the footer's own two offset fields.
  // The length is written directly (not patched afterwards) because the CRC covers it.
  s.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  s.u64(8 + 8 + 4);
  s.u64(has_summary ? summary_start : 0);
  s.u64(has_summary ? summary_offset_start : 0);
  const std::uint32_t summary_crc = has_summary ? detail::crc32(summary.data(), summary.size()) : 0;
  s.u32(summary_crc);
  write_raw(summary, false);
  write_raw(detail::kMagic, sizeof(detail::kMagic), false);
  if (std::fflush(file_) != 0) {
    throw McapError(McapError::Kind::kIo, path_, position_,
                    std::string("flush failed: ") + std::strerror(errno));
  }
  if (options_.sync_each_chunk) ::fsync(fileno(file_));
}

}  // namespace usv::bag
