#include "usv/bag/mcap_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include "compression.hpp"
#include "crc32.hpp"
#include "records.hpp"
#include "usv/bag/mcap_error.hpp"

namespace usv::bag {

namespace {

void check(const WriterOptions& options) {
  if (options.chunk_size == 0) throw std::invalid_argument("chunk_size must be positive");
}

}  // namespace

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : options_(std::move(options)) {
  check(options_);
  owned_output_ = std::make_unique<FileOutput>(path);
  out_ = owned_output_.get();
  write_magic_and_header();
}

McapWriter::McapWriter(McapOutput& output, WriterOptions options)
    : options_(std::move(options)), out_(&output) {
  check(options_);
  write_magic_and_header();
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; callers who care about the error call close() themselves.
    // An owned FileOutput closes its file when it goes.
  }
}

void McapWriter::write_magic_and_header() {
  detail::write_magic(*out_);
  detail::write(*out_, detail::Header{options_.profile, options_.library});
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
  detail::write(chunk_records_, schema);
  close_chunk_if_full();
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
  detail::write(chunk_records_, channel);
  close_chunk_if_full();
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
  detail::write(chunk_records_,
                detail::MessageRecord{channel_id, sequence, log_time, publish_time, data, size});
  close_chunk_if_full();
}

void McapWriter::close_chunk_if_full() {
  if (chunk_records_.size() >= options_.chunk_size) close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_records_.size() == 0) return;
  const std::vector<std::uint8_t>& records = chunk_records_.bytes();

  detail::ChunkRecord chunk;
  chunk.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  chunk.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  chunk.uncompressed_size = records.size();
  chunk.uncompressed_crc = detail::crc32(records.data(), records.size());
  chunk.compression = std::string(to_string(options_.compression));
  if (options_.compression == Compression::kNone) {
    chunk.records = records.data();
    chunk.records_size = records.size();
  } else {
    compressed_.clear();
    detail::compress(options_.compression, options_.compression_level, records.data(),
                     records.size(), compressed_);
    chunk.records = compressed_.data();
    chunk.records_size = compressed_.size();
  }

  ChunkIndex index;
  index.message_start_time = chunk.message_start_time;
  index.message_end_time = chunk.message_end_time;
  index.chunk_start_offset = out_->size();
  detail::write(*out_, chunk);
  index.chunk_length = out_->size() - index.chunk_start_offset;
  index.compression = chunk.compression;
  index.compressed_size = chunk.records_size;
  index.uncompressed_size = chunk.uncompressed_size;

  // Message indexes follow the chunk immediately, one per channel with messages in it.
  const std::uint64_t message_index_start = out_->size();
  for (auto& [channel_id, entries] : chunk_message_index_) {
    index.message_index_offsets[channel_id] = out_->size();
    detail::write(*out_, detail::MessageIndex{channel_id, std::move(entries)});
  }
  index.message_index_length = out_->size() - message_index_start;

  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;

  chunk_records_.clear();
  chunk_message_index_.clear();
  chunk_has_messages_ = false;

  // Completed chunks must reach the disk so a killed recorder loses only the chunk being filled.
  out_->flush(options_.sync_each_chunk);
}

void McapWriter::add_metadata(const Metadata& metadata) {
  if (closed_) throw std::logic_error("add_metadata after close");
  write_metadata_record(metadata);
}

void McapWriter::write_metadata_record(const Metadata& metadata) {
  const std::uint64_t offset = out_->size();
  detail::write(*out_, metadata);
  metadata_indexes_.push_back({offset, out_->size() - offset, metadata.name});
  ++statistics_.metadata_count;
}

void McapWriter::add_attachment(const Attachment& attachment) {
  if (closed_) throw std::logic_error("add_attachment after close");
  AttachmentIndex index;
  index.offset = out_->size();
  detail::write(*out_, attachment);
  index.length = out_->size() - index.offset;
  index.log_time = attachment.log_time;
  index.create_time = attachment.create_time;
  index.data_size = attachment.data.size();
  index.name = attachment.name;
  index.media_type = attachment.media_type;
  attachment_indexes_.push_back(std::move(index));
  ++statistics_.attachment_count;
}

void McapWriter::flush() {
  if (closed_) return;
  close_chunk();
  out_->flush(false);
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
  out_->close();
}

void McapWriter::write_summary_and_footer() {
  // The data-section CRC covers everything before DataEnd, magic included; the summary CRC
  // starts after it.
  detail::write(*out_, detail::DataEnd{out_->crc()});
  out_->reset_crc();

  // Grouped by opcode, each group named by a SummaryOffset.
  const std::uint64_t summary_start = out_->size();
  std::vector<detail::SummaryOffset> groups;
  auto group = [&](Opcode op, auto&& emit) {
    const std::uint64_t begin = out_->size();
    emit();
    if (out_->size() > begin) groups.push_back({op, begin, out_->size() - begin});
  };
  group(Opcode::kSchema, [&] {
    for (const auto& [id, schema] : schemas_) detail::write(*out_, schema);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& [id, channel] : channels_) detail::write(*out_, channel);
  });
  group(Opcode::kStatistics, [&] { detail::write(*out_, statistics_); });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndex& ci : chunk_indexes_) detail::write(*out_, ci);
  });
  group(Opcode::kMetadataIndex, [&] {
    for (const MetadataIndex& mi : metadata_indexes_) detail::write(*out_, mi);
  });
  group(Opcode::kAttachmentIndex, [&] {
    for (const AttachmentIndex& ai : attachment_indexes_) detail::write(*out_, ai);
  });
  const std::uint64_t summary_offset_start = out_->size();
  for (const detail::SummaryOffset& g : groups) detail::write(*out_, g);
  if (groups.empty()) {
    detail::write(*out_, detail::Footer{});
  } else {
    detail::write_footer_with_summary_crc(*out_, summary_start, summary_offset_start);
  }
  detail::write_magic(*out_);
  out_->flush(options_.sync_each_chunk);
}

}  // namespace usv::bag
