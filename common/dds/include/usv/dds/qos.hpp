#pragma once
// Topic names and the QoS profile each uses. The profiles themselves are in
// config/qos/usv_qos.xml, compiled into every binary.
#include <optional>
#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace usv::dds {

// DDS topic names carry ROS 2's "rt/" prefix, so a ROS 2 tool on the same domain
// sees /usv/chart, /usv/state, ...
namespace topics {
constexpr const char* kChart = "rt/usv/chart";      // nav_msgs/OccupancyGrid, latched
constexpr const char* kGoal = "rt/usv/goal";        // geometry_msgs/PoseStamped, latched
constexpr const char* kState = "rt/usv/state";      // usv_msgs/UsvState, lockstep
constexpr const char* kRadar = "rt/usv/radar";      // usv_msgs/RadarScan, lockstep
constexpr const char* kCmd = "rt/usv/cmd";          // usv_msgs/MoveCommand, lockstep
constexpr const char* kEpisode = "rt/usv/episode";  // usv_msgs/EpisodeEvent, keep all
constexpr const char* kPlan = "rt/usv/plan";        // nav_msgs/Path, latched
constexpr const char* kRosout = "rt/rosout";        // rcl_interfaces/Log
}  // namespace topics

namespace profiles {
constexpr const char* kLatchedWriter = "usv_latched_writer";
constexpr const char* kLatchedReader = "usv_latched_reader";
constexpr const char* kLockstepWriter = "usv_lockstep_writer";
constexpr const char* kLockstepReader = "usv_lockstep_reader";
constexpr const char* kEventsWriter = "usv_events_writer";
constexpr const char* kEventsReader = "usv_events_reader";
constexpr const char* kRosoutWriter = "usv_rosout_writer";
constexpr const char* kRosoutReader = "usv_rosout_reader";
}  // namespace profiles

// Loads the profiles once per process: the embedded ones, or `xml_file` instead.
// Throws std::runtime_error naming the file when Fast DDS rejects it.
void load_qos_profiles(const std::optional<std::string>& xml_file = std::nullopt);

// Participant discovery for a graph of processes that join at different times (a
// logger or recorder started late, a planner restarted). Fast DDS announces a new
// participant 5 times 100 ms apart, then every 3 s. On a loaded machine a late joiner
// often found a running participant only at that participant's next periodic
// announcement: a logger started 1.5 s after a chart node, both cores busy, logged the
// chart after ~3.0 s in 4 runs of 6 (0.8 s in the others), long enough to miss a whole
// short run. Here: 10 announcements 50 ms apart, then one every 500 ms (lease 10 s);
// the same test: 0.4-0.9 s in 6 of 6. The cost is a little more discovery traffic.
void use_fast_discovery(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace usv::dds
