#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "recording_types.hpp"
#include "usv/bag/mcap_types.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/recorder.hpp"

namespace usv::bag {

// The file a SplitWriter has open. The split writer writes only through this, so tests can hand
// it a fake that remembers what it was told; McapFileWriter is the real one.
class BagFileWriter {
 public:
  virtual ~BagFileWriter() = default;

  // Return the new schema's id (1, 2, ...) and channel's id (0, 1, ...).
  virtual std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                                   const std::string& text) = 0;
  virtual std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                                    const std::string& message_encoding,
                                    const KeyValueMap& metadata) = 0;
  virtual void write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
                     const std::uint8_t* data, std::size_t size) = 0;
  virtual void add_metadata(const Metadata& metadata) = 0;
  // Writes what completes the file (summary, footer). Called once.
  virtual void close() = 0;
  // Bytes in the file so far: what the size limit is checked against.
  virtual std::uint64_t bytes_written() const = 0;
  // message_start_time and message_end_time are read after close().
  virtual const Statistics& statistics() const = 0;
};

// Opens the file at a path for writing. Throws what the writer throws (McapError for McapWriter).
using OpenBagFile = std::function<std::unique_ptr<BagFileWriter>(const std::string& path)>;

// The real file: an McapWriter, used through its public API only.
class McapFileWriter final : public BagFileWriter {
 public:
  McapFileWriter(const std::string& path, const WriterOptions& options);

  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& text) override;
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const KeyValueMap& metadata) override;
  void write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* data, std::size_t size) override;
  void add_metadata(const Metadata& metadata) override;
  void close() override;
  std::uint64_t bytes_written() const override;
  const Statistics& statistics() const override;

 private:
  McapWriter writer_;
};

// Opens McapFileWriters with these options (compression, chunk size).
OpenBagFile mcap_files(WriterOptions options);

struct SplitWriterOptions {
  // The recording's folder, created by the split writer (it must not exist): FOLDER/<name>_0.mcap,
  // <name>_1.mcap, ... and FOLDER/metadata.yaml, where <name> is the folder's last component.
  std::string folder;
  // What metadata.yaml names; the files get it from the OpenBagFile.
  Compression compression = Compression::kZstd;
  std::uint64_t max_bytes = 0;  // per file; 0 = no split by size
  double max_duration_s = 0;    // per file; 0 = no split by time
};

// Writes a recording as a sequence of files, as rosbag2's SequentialWriter does, under the
// topics' ROS names ("rt/usv/chart" is recorded as "/usv/chart"): a new file
// starts when the current one has reached the size or duration limit, and every file is
// complete on its own. It declares every topic again and starts with a copy of each latched
// topic's last sample (its original log time), so playing only the third file still delivers
// the chart. metadata.yaml lists the files and the topics; it is rewritten (via rename) at
// construction, at each split and at close().
//
// Needs no DDS. Thread-safe: the recorder thread adds topics while the file thread writes and
// splits. Its one mutex is never held while it calls the TopicStats source, so no two parts'
// locks are ever held together.
class SplitWriter {
 public:
  // The topics for metadata.yaml (name, type, messages, lost), by name.
  using TopicStats = std::function<std::vector<TopicRecordStats>()>;
  // Where a file's age is measured from: steady_clock::now outside tests.
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  // Creates the folder and the first file, writes metadata.yaml. Throws std::runtime_error
  // naming the path when there is no folder name, it exists or cannot be created, and what
  // `open` throws.
  SplitWriter(SplitWriterOptions options, OpenBagFile open, TopicStats topic_stats,
              Clock clock = std::chrono::steady_clock::now);
  // Closes the current file if close() was not called (errors swallowed; metadata.yaml is left
  // as it was).
  ~SplitWriter();
  SplitWriter(const SplitWriter&) = delete;
  SplitWriter& operator=(const SplitWriter&) = delete;

  // Declares the topic in the current file and in every later one.
  TopicId add_topic(TopicChannel channel);
  // The QoS the topic's channel carries in the files still to come (the current file keeps
  // the one it was declared with).
  void update_topic_qos(TopicId topic, const ChannelQos& qos);

  // Writes the samples in order into the current file and keeps the last latched sample of each
  // topic (moving its bytes out of `samples`). Throws what the file throws (a full disk).
  void write(std::vector<RecordedSample>& samples);
  // Closes the current file and opens the next when the current one has reached a limit, and
  // then rewrites metadata.yaml. Checked after each batch, so a file overshoots the size by at
  // most one batch.
  void split_if_due();
  // Closes the current file (summary, footer) and rewrites metadata.yaml. No write() after it.
  void close();

  std::vector<std::string> files() const;

 private:
  struct Topic {
    TopicChannel channel;
    std::uint16_t channel_id = 0;  // in the current file
    std::optional<RecordedSample> last_latched;
  };
  struct File {
    std::string path;
    std::uint64_t messages = 0;  // samples written, not counting the latched copies
    Timestamp start_time = 0;    // log times of its first and last message, once closed
    Timestamp end_time = 0;
  };

  // With mutex_ held.
  bool split_due() const;
  void open_next_file();
  void close_file();
  void declare(Topic& topic);
  // The `rosbag2` Metadata record of the current file (its own messages and topics).
  void write_rosbag2_record();
  void write_metadata(const std::vector<TopicRecordStats>& topics) const;
  // Without mutex_ held: asks for the topics' figures, then writes.
  void rewrite_metadata();

  const SplitWriterOptions options_;
  const OpenBagFile open_;
  const TopicStats topic_stats_;
  const Clock clock_;
  std::string base_name_;

  mutable std::mutex mutex_;  // guards everything below
  std::unique_ptr<BagFileWriter> file_;
  std::chrono::steady_clock::time_point file_opened_;
  std::vector<Topic> topics_;               // by TopicId
  std::map<std::string, TopicId> by_name_;  // the order topics are declared in a new file
  std::vector<File> files_;
};

}  // namespace usv::bag
