#pragma once
// `usv bag convert`: a recording (one file or a split recording's files) rewritten as one MCAP
// file, with other compression and chunking, and only the topics chosen, as rosbag2's
// `ros2 bag convert` does with its output options. No DDS.
#include <cstdint>
#include <string>
#include <vector>

#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {

struct ConvertOptions {
  std::vector<std::string> files;  // in order: a split recording's files as bag_files() lists them
  std::string output;              // the .mcap file to write; must not exist
  Compression compression = Compression::kZstd;
  std::uint64_t chunk_size = 1024 * 1024;
  // As `usv bag play` chooses: names (DDS or ROS), then -e and -x expressions; none: every topic.
  std::vector<std::string> topics;
  std::string include_regex, exclude_regex;
  // Only this stretch of the recording, from its first message: skip `start_offset_s`, then keep
  // `duration_s` (< 0: to the end). As `play --start-offset` does, the last sample of each latched
  // topic from before the stretch is kept too (a trimmed recording still has its chart).
  double start_offset_s = 0;
  double duration_s = -1;
};

struct ConvertResult {
  std::uint64_t messages = 0;
  std::uint64_t topics = 0;           // topics written
  std::uint64_t skipped_repeats = 0;  // a split file's copies of latched samples of the file before
  std::uint64_t latched_kept = 0;     // latched samples from before the stretch, kept
};

// Writes `output` beside itself and renames it into place, so a failure leaves nothing behind.
// Messages in log-time order; a topic keeps its channel metadata (QoS, type name) and schema.
// Throws McapError for a bad input file, std::invalid_argument when the output exists or no topic
// is chosen (naming the files' topics).
ConvertResult convert(const ConvertOptions& options);

}  // namespace usv::bag
