#include "usv/bag/bag_convert.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "rosbag2_metadata.hpp"
#include "topic_filter.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/dds/topic_names.hpp"

namespace usv::bag {

namespace {

using usv::dds::dds_topic_name;
using usv::dds::ros_topic_name;

// A topic's identity across the files of a split recording: each file numbers its schemas and
// channels afresh, so the same topic may have other ids in each.
using SchemaKey = std::tuple<std::string, std::string, std::vector<std::uint8_t>>;
using ChannelKey = std::tuple<std::string, std::string, std::uint16_t>;  // topic, encoding, out schema

// `from` + `seconds`, saturated at the largest time (a double beyond the range is undefined to
// cast).
Timestamp later_by(Timestamp from, double seconds) {
  const double ns = seconds * 1e9;
  const double room_ns = static_cast<double>(std::numeric_limits<Timestamp>::max() - from);
  return ns < room_ns / 2 ? from + static_cast<Timestamp>(ns)
                          : std::numeric_limits<Timestamp>::max();
}

}  // namespace

ConvertResult convert(const ConvertOptions& options) {
  if (options.files.empty()) throw std::invalid_argument("no file to convert");
  if (std::filesystem::exists(options.output)) {
    throw std::invalid_argument(options.output + ": exists; convert writes a new file");
  }
  const TopicFilter filter(options.topics.empty() && options.include_regex.empty(), options.topics,
                           options.include_regex, options.exclude_regex);
  ReaderOptions ro;
  ro.verify_data_crc = false;  // chunks are CRC-checked as they are read
  std::vector<std::unique_ptr<McapReader>> readers;
  for (const auto& f : options.files) readers.push_back(std::make_unique<McapReader>(f, ro));

  std::set<std::string> all_topics, chosen;
  for (const auto& r : readers) {
    for (const auto& [id, c] : r->channels()) {
      all_topics.insert(ros_topic_name(dds_topic_name(c.topic)));
      if (filter.wanted(dds_topic_name(c.topic))) chosen.insert(ros_topic_name(dds_topic_name(c.topic)));
    }
  }
  if (chosen.empty()) {
    std::string held;
    for (const auto& t : all_topics) held += (held.empty() ? "" : ", ") + t;
    throw std::invalid_argument("nothing to convert: --topics, -e and -x choose none of the topics of " +
                                options.files.front() + " (" + held + ")");
  }

  WriterOptions wo;
  wo.compression = options.compression;
  wo.chunk_size = options.chunk_size;
  wo.profile = readers.front()->profile();
  ConvertResult result;
  result.topics = chosen.size();
  const std::string tmp_path = options.output + ".converting";
  try {
    McapWriter writer(tmp_path, wo);
    // The first file's metadata records, but for the two that describe a file's own messages:
    // the writer adds its channel byte counts itself, and rosbag2's record is made anew below.
    bool rosbag2_record = false;
    for (const Metadata& m : readers.front()->read_metadata()) {
      if (m.name == kRosbag2MetadataName) rosbag2_record = true;
      if (m.name != kChannelBytesMetadataName && m.name != kRosbag2MetadataName) writer.add_metadata(m);
    }
    // The output's topics, for rosbag2's record: ROS name, type (pkg/msg/T) and QoS.
    struct WrittenTopic {
      std::string name, type;
      ChannelQos qos;
    };
    std::map<std::uint16_t, WrittenTopic> written;
    std::map<SchemaKey, std::uint16_t> schema_ids;
    std::map<ChannelKey, std::uint16_t> channel_ids;
    std::set<std::uint16_t> latched;  // output channels of latched (transient local) topics
    // The stretch kept, and each latched topic's last sample before it (written at its start).
    const Timestamp window_start =
        later_by(earliest_log_time(readers), std::max(options.start_offset_s, 0.0));
    const Timestamp window_end = options.duration_s < 0
                                     ? std::numeric_limits<Timestamp>::max()
                                     : later_by(window_start, options.duration_s);
    std::map<std::uint16_t, Message> before_window;
    const auto write_latched_before_window = [&] {
      std::vector<Message> kept;
      for (auto& [id, m] : before_window) kept.push_back(std::move(m));
      before_window.clear();
      std::sort(kept.begin(), kept.end(),
                [](const Message& a, const Message& b) { return a.log_time < b.log_time; });
      for (const Message& m : kept) writer.write(m);
      result.latched_kept += kept.size();
      result.messages += kept.size();
    };
    bool in_window = false;
    Timestamp previous_end = 0;
    for (std::size_t i = 0; i < readers.size(); ++i) {
      McapReader& r = *readers[i];
      for (const Attachment& a : r.read_attachments()) writer.add_attachment(a);
      // This file's channel ids -> the output's, for the chosen topics.
      std::map<std::uint16_t, std::uint16_t> out_channel;
      for (const auto& [id, c] : r.channels()) {
        if (!filter.wanted(dds_topic_name(c.topic))) continue;
        std::uint16_t out_schema = 0;
        if (const auto s = r.schemas().find(c.schema_id); c.schema_id != 0 && s != r.schemas().end()) {
          const SchemaKey key{s->second.name, s->second.encoding, s->second.data};
          const auto found = schema_ids.find(key);
          out_schema = found != schema_ids.end()
                           ? found->second
                           : schema_ids[key] = writer.add_schema(s->second.name, s->second.encoding, s->second.data);
        }
        const ChannelKey key{c.topic, c.message_encoding, out_schema};
        if (const auto found = channel_ids.find(key); found != channel_ids.end()) {
          out_channel[id] = found->second;
          continue;
        }
        const std::uint16_t out = channel_ids[key] = writer.add_channel(out_schema, c.topic, c.message_encoding, c.metadata);
        out_channel[id] = out;
        WrittenTopic& w = written[out];
        w.name = ros_topic_name(dds_topic_name(c.topic));
        const std::optional<ChannelQos> qos = read_qos(c.metadata);
        w.qos = qos.value_or(ChannelQos{});
        // As the player: a channel that does not say is replayed latched.
        if (!qos || qos->durability != Durability::kVolatile) latched.insert(out);
        // rosbag2 names a type pkg/msg/T; an omgidl schema is named pkg::msg::T.
        if (const auto sch = r.schemas().find(c.schema_id); sch != r.schemas().end()) {
          w.type = sch->second.name;
          for (std::size_t at; (at = w.type.find("::")) != std::string::npos;) w.type.replace(at, 2, "/");
        }
      }
      // A split file starts with copies of the latched samples of the file before (as the
      // player skips them): they are in the output already.
      const Timestamp first_new = i > 0 ? previous_end + 1 : 0;
      Timestamp file_end = previous_end;
      MessageFilter up_to_the_end;
      up_to_the_end.end_time = window_end;
      r.for_each_message(up_to_the_end, ReadOrder::kLogTime,
                         [&](const Channel& c, const Message& m) {
                           file_end = std::max(file_end, m.log_time);
                           const auto out = out_channel.find(c.id);
                           if (out == out_channel.end()) return;
                           if (m.log_time < first_new) {
                             ++result.skipped_repeats;
                             return;
                           }
                           Message copy = m;
                           copy.channel_id = out->second;
                           if (m.log_time < window_start) {
                             if (latched.count(copy.channel_id))
                               before_window[copy.channel_id] = std::move(copy);
                             return;
                           }
                           if (!in_window) {
                             write_latched_before_window();
                             in_window = true;
                           }
                           writer.write(copy);
                           ++result.messages;
                         });
      previous_end = file_end;
    }
    if (!in_window) write_latched_before_window();  // a stretch past the last message
    if (rosbag2_record) {
      // The output's own BagMetadata, as the recorder writes into each of its files.
      const Statistics& stats = writer.statistics();
      std::vector<Rosbag2Topic> topics;
      for (const auto& [id, t] : written) {
        const auto count = stats.channel_message_counts.find(id);
        topics.push_back({t.name, t.type, t.qos, count == stats.channel_message_counts.end() ? 0 : count->second});
      }
      const Rosbag2File file{std::filesystem::path(options.output).filename().string(), stats.message_start_time,
                             stats.message_end_time, stats.message_count};
      Metadata record;
      record.name = kRosbag2MetadataName;
      record.metadata[kRosbag2SerializedMetadataKey] = rosbag2_metadata_yaml({file}, topics, 0);
      record.metadata[kRosbag2DistroKey] = kRosbag2Distro;
      writer.add_metadata(record);
    }
    writer.close();
  } catch (...) {
    std::remove(tmp_path.c_str());
    throw;
  }
  if (std::rename(tmp_path.c_str(), options.output.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    throw McapError(McapError::Kind::kIo, options.output, 0, "cannot rename the converted file into place");
  }
  return result;
}

}  // namespace usv::bag
