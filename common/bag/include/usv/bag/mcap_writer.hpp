#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "usv/bag/mcap_io.hpp"
#include "usv/bag/mcap_types.hpp"

namespace usv::bag {

// A chunk is held in memory until it is this large: past a GiB a crash loses that much, and
// --chunk-size 99999999999999 held the whole recording in memory.
constexpr std::uint64_t kMaxChunkSize = 1ull << 30;

struct WriterOptions {
  // Chunk compression. zstd level 1 keeps a recorder ahead of its topics; lz4 is faster still.
  Compression compression = Compression::kZstd;
  // 0 picks the library default used for recording (zstd 1, lz4 frame default).
  int compression_level = 0;
  // A chunk is closed once its uncompressed records reach this many bytes. A crash loses at most
  // the chunk being filled, so this is also the data-loss bound.
  std::uint64_t chunk_size = 1024 * 1024;  // at most kMaxChunkSize
  // Also fsync() after each chunk, so a power cut (not only a killed process) keeps it.
  bool sync_each_chunk = false;
  // The Header's profile: "ros2" promises ros2msg/ros2idl schemas and rosbag2's
  // offered_qos_profiles YAML (the recorder sets it for ros2msg recordings); "" promises nothing.
  std::string profile;
  std::string library = "usv-planning";
};

// Writes one MCAP file: chunked messages with per-chunk message indexes, then a full summary
// (schemas, channels, statistics, chunk/metadata/attachment indexes, summary offsets).
//
// Schema and Channel records go into the chunk being filled when they are added, so every
// registered channel reaches the file even if it never carries a message (a latched topic the
// recorder saw but nobody published on stays visible to the player).
//
// Not thread-safe: a recorder serialises calls (one writer thread fed by a queue).
class McapWriter {
 public:
  // Creates or truncates `path` and writes the magic and Header. Throws McapError (kIo).
  explicit McapWriter(const std::string& path, WriterOptions options = {});
  // Writes into `output` (which must be empty and outlive the writer), e.g. a MemoryOutput in
  // tests. Offsets in the file are `output.size()` values.
  explicit McapWriter(McapOutput& output, WriterOptions options = {});
  // Closes the file if close() was not called; errors are swallowed there, so call close().
  ~McapWriter();

  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the new schema's id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::vector<std::uint8_t>& data);
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& text);
  // Keeps `schema.id` (used by recover() to preserve ids). Throws std::invalid_argument if the id
  // is zero or already used by a different schema.
  void add_schema(const Schema& schema);

  // Returns the new channel's id (0, 1, ...). Throws std::invalid_argument for an unknown
  // non-zero schema id.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const KeyValueMap& metadata = {});
  // Keeps `channel.id`; throws std::invalid_argument if it is taken by a different channel.
  void add_channel(const Channel& channel);

  // Appends one message to the current chunk, closing the chunk when it is full.
  // Throws std::invalid_argument for an unknown channel, McapError (kIo) on a write failure.
  void write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* data, std::size_t size, std::uint32_t sequence);
  // Uses a per-channel counter for the sequence number.
  void write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* data, std::size_t size);
  void write(const Message& message);

  // Metadata and attachments live outside chunks; the chunk being filled is unaffected.
  void add_metadata(const Metadata& metadata);
  void add_attachment(const Attachment& attachment);

  // Closes the current chunk (if it holds any record) and flushes the file.
  void flush();
  // Writes the last chunk, DataEnd, summary, footer and magic. Idempotent.
  void close();

  std::uint64_t bytes_written() const { return out_->size(); }
  const Statistics& statistics() const { return statistics_; }

 private:
  void write_magic_and_header();
  void close_chunk_if_full();
  void close_chunk();
  void write_metadata_record(const Metadata& metadata);
  void write_summary_and_footer();

  WriterOptions options_;
  std::unique_ptr<McapOutput> owned_output_;  // set when the writer opened the file itself
  McapOutput* out_ = nullptr;                 // the file; its CRC is the data-section CRC
  bool closed_ = false;

  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::uint16_t, std::uint32_t> next_sequence_;
  std::map<std::uint16_t, std::uint64_t> channel_bytes_;
  std::uint16_t next_schema_id_ = 1;
  std::uint16_t next_channel_id_ = 0;

  // The chunk being filled: uncompressed records, time range, per-channel (log_time, offset).
  MemoryOutput chunk_records_{"chunk", false};
  Timestamp chunk_start_time_ = 0;
  Timestamp chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, std::vector<std::pair<Timestamp, std::uint64_t>>> chunk_message_index_;

  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<std::uint8_t> compressed_;  // the chunk being written, compressed
};

}  // namespace usv::bag
