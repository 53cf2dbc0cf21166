#include "split_writer.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "rosbag2_metadata.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/dds/topic_names.hpp"

namespace usv::bag {

namespace fs = std::filesystem;

McapFileWriter::McapFileWriter(const std::string& path, const WriterOptions& options)
    : writer_(path, options) {}

std::uint16_t McapFileWriter::add_schema(const std::string& name, const std::string& encoding,
                                         const std::string& text) {
  return writer_.add_schema(name, encoding, text);
}

std::uint16_t McapFileWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                          const std::string& message_encoding,
                                          const KeyValueMap& metadata) {
  return writer_.add_channel(schema_id, topic, message_encoding, metadata);
}

void McapFileWriter::write(std::uint16_t channel_id, Timestamp log_time, Timestamp publish_time,
                           const std::uint8_t* data, std::size_t size) {
  writer_.write(channel_id, log_time, publish_time, data, size);
}

void McapFileWriter::add_metadata(const Metadata& metadata) { writer_.add_metadata(metadata); }

void McapFileWriter::close() { writer_.close(); }

std::uint64_t McapFileWriter::bytes_written() const { return writer_.bytes_written(); }

const Statistics& McapFileWriter::statistics() const { return writer_.statistics(); }

OpenBagFile mcap_files(WriterOptions options) {
  return [options](const std::string& path) -> std::unique_ptr<BagFileWriter> {
    return std::make_unique<McapFileWriter>(path, options);
  };
}

SplitWriter::SplitWriter(SplitWriterOptions options, OpenBagFile open, TopicStats topic_stats,
                         Clock clock)
    : options_(std::move(options)),
      open_(std::move(open)),
      topic_stats_(std::move(topic_stats)),
      clock_(std::move(clock)) {
  if (options_.folder.empty()) throw std::runtime_error("no output path (-o)");
  fs::path folder(options_.folder);
  // "rec/" names the folder rec; "/" is its own parent, so stop there.
  while (folder.has_relative_path() && folder.filename().empty()) folder = folder.parent_path();
  base_name_ = folder.filename().string();

  std::error_code ec;
  if (fs::exists(folder, ec)) {
    throw std::runtime_error(folder.string() + ": output path already exists");
  }
  if (!fs::create_directories(folder, ec) || ec) {
    throw std::runtime_error(folder.string() + ": cannot create the output folder: " +
                             (ec ? ec.message() : std::string("unknown error")));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_next_file();
  }
  rewrite_metadata();
}

SplitWriter::~SplitWriter() {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    close_file();
  } catch (...) {
  }
}

TopicId SplitWriter::add_topic(TopicChannel channel) {
  std::lock_guard<std::mutex> lock(mutex_);
  const TopicId id = topics_.size();
  by_name_.emplace(channel.topic, id);
  topics_.push_back({std::move(channel), 0, std::nullopt});
  if (file_) declare(topics_.back());
  return id;
}

void SplitWriter::update_topic_qos(TopicId topic, const ChannelQos& qos) {
  std::lock_guard<std::mutex> lock(mutex_);
  topics_.at(topic).channel.qos = qos;
}

void SplitWriter::write(std::vector<RecordedSample>& samples) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!file_) throw std::logic_error("SplitWriter::write after close");
  for (RecordedSample& s : samples) {
    Topic& t = topics_[s.topic];
    file_->write(t.channel_id, s.log_time, s.publish_time, s.bytes.data(), s.bytes.size());
    if (s.latched) t.last_latched = std::move(s);
  }
  files_.back().messages += samples.size();
}

void SplitWriter::split_if_due() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!file_ || !split_due()) return;
    close_file();
    open_next_file();
  }
  rewrite_metadata();
}

void SplitWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    close_file();
  }
  rewrite_metadata();
}

std::vector<std::string> SplitWriter::files() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> paths;
  for (const File& f : files_) paths.push_back(f.path);
  return paths;
}

// The limits, as rosbag2's should_split_bagfile: bytes so far, and the file's age.
bool SplitWriter::split_due() const {
  if (options_.max_bytes > 0 && file_->bytes_written() >= options_.max_bytes) return true;
  return options_.max_duration_s > 0 &&
         std::chrono::duration<double>(clock_() - file_opened_).count() >= options_.max_duration_s;
}

void SplitWriter::open_next_file() {
  const std::string path =
      (fs::path(options_.folder) / (base_name_ + "_" + std::to_string(files_.size()) + ".mcap"))
          .string();
  file_ = open_(path);
  files_.push_back({path});
  file_opened_ = clock_();
  for (const auto& [name, id] : by_name_) {
    Topic& t = topics_[id];
    declare(t);
    if (t.last_latched) {
      const RecordedSample& s = *t.last_latched;
      file_->write(t.channel_id, s.log_time, s.publish_time, s.bytes.data(), s.bytes.size());
    }
  }
}

void SplitWriter::close_file() {
  if (!file_) return;
  write_rosbag2_record();
  file_->close();
  const Statistics& s = file_->statistics();
  files_.back().start_time = s.message_start_time;
  files_.back().end_time = s.message_end_time;
  file_.reset();
}

void SplitWriter::declare(Topic& topic) {
  const TopicChannel& c = topic.channel;
  std::uint16_t schema_id = 0;  // "no schema"
  if (c.schema_text) {
    // rosbag2 names a ros2msg schema as ROS does; omgidl decoders look the name up in the IDL.
    const std::string name = c.schema_encoding == SchemaEncoding::kRos2Msg
                                 ? c.ros_type_name
                                 : ros_name_to_idl_scoped(c.ros_type_name);
    schema_id = file_->add_schema(name, to_string(c.schema_encoding), *c.schema_text);
  }
  KeyValueMap metadata;
  write_qos(c.qos, metadata);
  metadata[kDdsTypeNameKey] = c.dds_type_name;
  metadata[kRosTypeNameKey] = c.ros_type_name;
  metadata[kOfferedQosProfilesKey] = offered_qos_profiles_yaml(c.qos);
  topic.channel_id =
      file_->add_channel(schema_id, usv::dds::ros_topic_name(c.topic), "cdr", metadata);
}

void SplitWriter::write_rosbag2_record() {
  const Statistics& stats = file_->statistics();
  std::vector<Rosbag2Topic> topics;
  for (const auto& [name, id] : by_name_) {
    const Topic& t = topics_[id];
    const auto count = stats.channel_message_counts.find(t.channel_id);
    topics.push_back({usv::dds::ros_topic_name(name), t.channel.ros_type_name, t.channel.qos,
                      count == stats.channel_message_counts.end() ? 0 : count->second});
  }
  const Rosbag2File file{fs::path(files_.back().path).filename().string(), stats.message_start_time,
                         stats.message_end_time, stats.message_count};
  Metadata record;
  record.name = kRosbag2MetadataName;
  record.metadata[kRosbag2SerializedMetadataKey] = rosbag2_metadata_yaml({file}, topics, 0);
  record.metadata[kRosbag2DistroKey] = kRosbag2Distro;
  file_->add_metadata(record);
}

// The topics' figures come from the subscriber, whose lock must not be taken under ours.
void SplitWriter::rewrite_metadata() {
  const std::vector<TopicRecordStats> topics = topic_stats_();
  std::lock_guard<std::mutex> lock(mutex_);
  write_metadata(topics);
}

void SplitWriter::write_metadata(const std::vector<TopicRecordStats>& topics) const {
  const fs::path path = fs::path(options_.folder) / "metadata.yaml";
  const std::string tmp = path.string() + ".tmp";
  std::ofstream out(tmp);
  if (!out) throw std::runtime_error(tmp + ": cannot write the recording's metadata: " + std::strerror(errno));
  std::vector<Rosbag2File> rosbag2_files;
  for (const File& f : files_) {
    rosbag2_files.push_back(
        {fs::path(f.path).filename().string(), f.start_time, f.end_time, f.messages});
  }
  std::vector<Rosbag2Topic> rosbag2_topics;
  for (const TopicRecordStats& t : topics) {
    const auto it = by_name_.find(t.topic);
    const std::string type = it == by_name_.end() ? "" : topics_[it->second].channel.ros_type_name;
    rosbag2_topics.push_back({usv::dds::ros_topic_name(t.topic), type, t.qos, t.messages});
  }
  out << "rosbag2_bagfile_information:\n"
      << rosbag2_metadata_yaml(rosbag2_files, rosbag2_topics, 2);
  out << "# usv bag record: the files of this recording, in order.\n";
  out << "storage_identifier: mcap\ncompression: \"" << to_string(options_.compression) << "\"\n";
  out << "files:\n";
  for (const File& f : files_) {
    out << "  - path: " << fs::path(f.path).filename().string() << "\n";
    out << "    message_count: " << f.messages << "\n";
    out << "    start_time_ns: " << f.start_time << "\n";
    out << "    end_time_ns: " << f.end_time << "\n";
  }
  out << "topics:\n";
  for (const TopicRecordStats& t : topics) {
    out << "  - name: " << usv::dds::ros_topic_name(t.topic) << "\n    type: " << t.dds_type_name
        << "\n    message_count: " << t.messages << "\n    lost: " << t.missing() << "\n";
  }
  out.close();
  if (!out) throw std::runtime_error(tmp + ": writing the recording's metadata failed (disk full?)");
  // Written beside and renamed over, so a reader never sees half a metadata.yaml; the
  // error_code overload, so a failure names the file rather than escaping as filesystem_error.
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot replace the recording's metadata: " + ec.message());
}

}  // namespace usv::bag
