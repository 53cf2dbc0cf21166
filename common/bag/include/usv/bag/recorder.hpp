#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_types.hpp"
#include "usv/bag/schema_encoding.hpp"

namespace usv::bag {

struct RecorderOptions {
  // A folder, created by the recorder (it must not exist): OUT/<name>_0.mcap, <name>_1.mcap, ...
  // and OUT/metadata.yaml, where <name> is the folder's last path component.
  std::string output;
  bool all_topics = false;          // -a
  std::vector<std::string> topics;  // DDS ("rt/usv/chart") or ROS ("/usv/chart") names
  std::string include_regex;        // -e, matched against both names; "" = none
  std::string exclude_regex;        // -x, applied after the others; "" = none
  std::uint64_t max_bag_size = 0;   // bytes per file; 0 = no split by size
  double max_bag_duration_s = 0;    // seconds per file; 0 = no split by time
  Compression compression = Compression::kZstd;
  std::uint64_t chunk_size = 1024 * 1024;
  // --schema-encoding: ros2msg files are rosbag2's own; omgidl is the layout before (with ROS
  // topic names now too).
  SchemaEncoding schema_encoding = SchemaEncoding::kRos2Msg;
  int domain_id = 0;
  // After a pass that took samples, wait this long before looking again, so that samples are
  // taken in batches: each wake-up of a thread blocked on the WaitSet costs Fast DDS's receiving
  // thread a futex wake and a reader-mutex hand-off. Waking per sample or two cost the recorder
  // ~23 us of CPU per 200-byte message, 1 ms batches ~15-19 us (bench_record). Adds at most this
  // much delay between receipt and file, nothing to log times; 0 = look again at once.
  std::chrono::microseconds batch_wait{1000};
};

// What the recorder saw on one topic.
struct TopicRecordStats {
  std::string topic;
  std::string dds_type_name;
  bool has_schema = false;  // a schema from idl/ was written
  ChannelQos qos;
  std::uint64_t writers = 0;  // writers discovered
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t lost = 0;           // SAMPLE_LOST status of the reader
  std::uint64_t rejected = 0;       // SAMPLE_REJECTED status of the reader
  std::uint64_t sequence_gaps = 0;  // samples missing between two received from one writer

  // Samples the recording is missing, as far as it can tell (a lower bound: nothing shows a
  // loss before a writer's first or after its last received sample). The counters overlap:
  // Fast DDS raises SAMPLE_LOST for the very sequence gaps counted here (a best-effort run at
  // 50k/s counted each lost sample twice when they were added), and a rejected sample leaves a
  // gap too. Either may see losses the other cannot (gaps: samples a writer skipped with a GAP;
  // SAMPLE_LOST: losses after the last received sample), so the larger is reported. On a
  // reliable topic a rejected sample (reader history full) is not acknowledged and is sent
  // again, so it is not missing unless it also leaves a gap or a SAMPLE_LOST.
  std::uint64_t missing() const {
    const bool reliable = qos.reliability == Reliability::kReliable;
    return std::max(lost + (reliable ? 0 : rejected), sequence_gaps);
  }
};

struct RecordSummary {
  std::vector<std::string> files;
  std::vector<TopicRecordStats> topics;  // by topic name
  std::uint64_t messages = 0;
  std::uint64_t lost = 0;  // TopicRecordStats::missing() over all topics
  std::string peers;       // dds::PeerWatch::report: peers heard, (secured) authenticated
};

// Records DDS topics into split MCAP files, like `ros2 bag record`.
//
// Topics and types come from DDS discovery at run time (a participant listener's
// on_publisher_discovery, which only queues the writer's topic, type and QoS and wakes the
// recorder thread); the recorder thread creates one pass-through reader per topic, with the
// first writer's reliability and durability (so a latched topic's last sample reaches a late
// recorder), KEEP_ALL history, and stores the serialized bytes as received.
//
// A facade over three parts (src/): TopicSubscriber (discovery, filter, readers, loss counts)
// on the caller's thread, SampleQueue and its file thread, and SplitWriter (files, splits,
// latched copies, metadata.yaml).
class Recorder {
 public:
  // Creates the output folder, the first file and the participant. Throws std::runtime_error
  // (or McapError) naming the path when the folder exists or cannot be created, and
  // std::regex_error for a bad expression.
  explicit Recorder(RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until stop(); then takes what is left, closes the file (summary, footer) and
  // writes metadata.yaml. Call from one thread.
  void run();
  // Thread-safe, also from a signal-handling thread.
  void stop();

  RecordSummary summary() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// The MCAP files of a recording: a folder's <name>_N.mcap in index order, or the file itself.
// Throws std::runtime_error when the path does not exist or a folder holds no .mcap file.
std::vector<std::string> bag_files(const std::string& path);

}  // namespace usv::bag
