#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "usv/bag/mcap_types.hpp"

namespace usv::bag {

struct ChannelInfo {
  std::uint16_t id = 0;
  std::string topic;
  std::string schema_name;
  std::string schema_encoding;
  std::string message_encoding;
  KeyValueMap metadata;
  std::uint64_t message_count = 0;
  std::uint64_t byte_size = 0;  // sum of message payload sizes
};

struct BagInfo {
  std::string path;
  std::uint64_t file_size = 0;
  bool summary_present = false;
  bool complete = false;
  std::uint64_t unreadable_bytes = 0;
  std::uint64_t message_count = 0;
  Timestamp start_time = 0;
  Timestamp end_time = 0;
  Timestamp duration = 0;  // end_time - start_time
  std::uint64_t chunk_count = 0;
  std::map<std::string, std::uint64_t> chunks_by_compression;  // "" = uncompressed
  std::uint64_t compressed_bytes = 0;                          // chunk records as stored
  std::uint64_t uncompressed_bytes = 0;                        // chunk records once decompressed
  std::vector<ChannelInfo> channels;                           // by channel id
};

// Summarises a file like `rosbag info`. Uses only the summary when it is present and carries our
// per-channel byte sizes; otherwise reads every message once. Throws McapError.
BagInfo info(const std::string& path);

struct RecoverResult {
  bool input_was_complete = false;
  std::uint64_t chunks_kept = 0;
  std::uint64_t messages_kept = 0;
  std::uint64_t unreadable_bytes = 0;  // tail of the input that held no complete record
  std::string stop_reason;
};

struct WriterOptions;

// Rewrites `in_path` (typically truncated by a killed recorder) into `out_path` as a complete
// file: every message of every complete chunk, all schemas and channels with their ids, metadata
// and attachments that were complete, a fresh summary and footer. Chunks are re-encoded with the
// compression of the input's first chunk. Throws McapError if the input is corrupt (bad CRC,
// bad magic) rather than merely cut short; `out_path` is then not created.
RecoverResult recover(const std::string& in_path, const std::string& out_path);

}  // namespace usv::bag
