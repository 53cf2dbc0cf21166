#include "usv/graph/recorded_episodes.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/graph/episode_assembler.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"

namespace usv::graph {

namespace {

template <class PubSubType>
typename PubSubType::type decode(const bag::Message& m, const std::string& file,
                                 const std::string& topic) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  typename PubSubType::type out;
  if (!type.deserialize(&payload, &out)) {
    throw std::runtime_error(file + ": a " + topic + " message (sequence " +
                             std::to_string(m.sequence) + ") does not decode as " + type.getName());
  }
  return out;
}

}  // namespace

RecordedEpisodes read_recorded_episodes(const std::string& bag_path) {
  RecordedEpisodes out;
  EpisodeAssembler assembler;
  bool has_episode_channel = false;
  bag::Timestamp previous_end = 0;
  for (const auto& file : bag::bag_files(bag_path)) {
    bag::McapReader reader(file);  // a McapError names the file and the offset
    for (const auto& [id, c] : reader.channels()) {
      if (dds::ros_topic_name(c.topic) == "/usv/episode") has_episode_channel = true;
    }
    bag::MessageFilter filter;
    // A split file starts with copies of the latched samples of the one before.
    filter.start_time = previous_end ? previous_end + 1 : 0;
    bag::Timestamp end = previous_end;
    for (const auto& [channel, message] : reader.messages(filter)) {
      end = std::max(end, message.log_time);
      const std::string topic = dds::ros_topic_name(channel.topic);
      if (topic == "/usv/episode") {
        if (auto done =
                assembler.add(decode<usv_msgs::msg::EpisodeEventPubSubType>(message, file, topic)))
          out.episodes.push_back(std::move(*done));
      } else if (topic == "/usv/radar" && out.radar_range_m == 0.0) {
        out.radar_range_m =
            decode<usv_msgs::msg::RadarScanPubSubType>(message, file, topic).range_m();
      }
    }
    previous_end = end;
  }
  if (!has_episode_channel) {
    throw std::runtime_error(bag_path +
                             ": the recording has no /usv/episode channel (record it with "
                             "usv bag record -a while the graph runs)");
  }
  out.incomplete = assembler.incomplete();
  out.step_gaps = assembler.gaps();
  return out;
}

}  // namespace usv::graph
