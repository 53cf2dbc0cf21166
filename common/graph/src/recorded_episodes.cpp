#include "usv/graph/recorded_episodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <unordered_map>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/graph/episode_assembler.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/RadarScanPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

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

std::uint64_t stamp_key(const builtin_interfaces::msg::Time& t) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(t.sec())) * 1000000000ull +
         t.nanosec();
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

const core::Grid* RecordedPlannerViews::belief_at(int episode, int step) const {
  auto it = beliefs.upper_bound({episode, step});
  if (it == beliefs.begin()) return nullptr;
  return &std::prev(it)->second;
}

const std::vector<core::Cell>* RecordedPlannerViews::route_at(int episode, int step) const {
  auto it = routes.upper_bound({episode, step});
  if (it == routes.begin()) return nullptr;
  --it;
  return it->first.first == episode ? &it->second : nullptr;
}

RecordedPlannerViews read_recorded_planner_views(const std::string& bag_path,
                                                 const core::Grid& chart, int last_episode) {
  RecordedPlannerViews out;
  std::unordered_map<std::uint64_t, RecordedPlannerViews::Step> steps;  // state stamp -> step
  // Samples whose state was not read yet (the recorder's clock orders topics only roughly).
  std::vector<std::pair<std::uint64_t, core::Grid>> pending_beliefs;
  std::vector<std::pair<std::uint64_t, std::vector<core::Cell>>> pending_routes;
  const auto keep = [&](auto& map, std::uint64_t stamp, auto&& value) {
    const auto s = steps.find(stamp);
    if (s == steps.end()) return false;
    if (s->second.first <= last_episode) map[s->second] = std::move(value);
    return true;
  };
  bag::Timestamp previous_end = 0;
  for (const auto& file : bag::bag_files(bag_path)) {
    bag::McapReader reader(file);
    bag::MessageFilter filter;
    filter.start_time = previous_end ? previous_end + 1 : 0;  // as read_recorded_episodes
    bag::Timestamp end = previous_end;
    for (const auto& [channel, message] : reader.messages(filter)) {
      end = std::max(end, message.log_time);
      const std::string topic = dds::ros_topic_name(channel.topic);
      if (topic == "/usv/state") {
        const auto state = decode<usv_msgs::msg::UsvStatePubSubType>(message, file, topic);
        steps[stamp_key(state.header().stamp())] = {static_cast<int>(state.episode()),
                                                    static_cast<int>(state.step())};
      } else if (topic == "/usv/belief") {
        const auto msg = decode<nav_msgs::msg::OccupancyGridPubSubType>(message, file, topic);
        if (msg.info().width() != static_cast<std::uint32_t>(chart.width()) ||
            msg.info().height() != static_cast<std::uint32_t>(chart.height())) {
          throw std::runtime_error(
              file + ": a /usv/belief map (sequence " + std::to_string(message.sequence) + ") is " +
              std::to_string(msg.info().width()) + "x" + std::to_string(msg.info().height()) +
              " cells, the chart " + std::to_string(chart.width()) + "x" +
              std::to_string(chart.height()) + "; is it the chart the graph ran on?");
        }
        core::Grid belief;
        try {
          belief = dds::from_occupancy_grid(msg);
        } catch (const std::exception& e) {
          throw std::runtime_error(file + ": a /usv/belief map (sequence " +
                                   std::to_string(message.sequence) + "): " + e.what());
        }
        const std::uint64_t stamp = stamp_key(msg.header().stamp());
        if (!keep(out.beliefs, stamp, belief))
          pending_beliefs.emplace_back(stamp, std::move(belief));
      } else if (topic == "/usv/plan") {
        const auto msg = decode<nav_msgs::msg::PathPubSubType>(message, file, topic);
        std::vector<core::Cell> route;
        for (const auto& pose : msg.poses()) {
          const core::Cell c{
              static_cast<int>(
                  std::floor((pose.pose().position().x() - chart.origin_x()) / chart.resolution())),
              static_cast<int>(std::floor((pose.pose().position().y() - chart.origin_y()) /
                                          chart.resolution()))};
          if (!chart.in_bounds(c)) {
            throw std::runtime_error(file + ": a /usv/plan pose (sequence " +
                                     std::to_string(message.sequence) + ") is off the chart at (" +
                                     std::to_string(pose.pose().position().x()) + ", " +
                                     std::to_string(pose.pose().position().y()) +
                                     ") m; is it the chart the graph ran on?");
          }
          route.push_back(c);
        }
        const std::uint64_t stamp = stamp_key(msg.header().stamp());
        if (!keep(out.routes, stamp, route)) pending_routes.emplace_back(stamp, std::move(route));
      }
    }
    previous_end = end;
  }
  for (auto& [stamp, belief] : pending_beliefs) keep(out.beliefs, stamp, belief);
  for (auto& [stamp, route] : pending_routes) keep(out.routes, stamp, route);
  return out;
}

}  // namespace usv::graph
