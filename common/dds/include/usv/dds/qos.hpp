#pragma once
// Topic names and the QoS profile each uses. The profiles themselves, the participant's
// among them, are in config/qos/usv_qos.xml, compiled into every binary.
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
constexpr const char* kBelief = "rt/usv/belief";    // nav_msgs/OccupancyGrid, latched
constexpr const char* kFix = "rt/usv/fix";          // sensor_msgs/NavSatFix (geo charts), lockstep
constexpr const char* kRosout = "rt/rosout";        // rcl_interfaces/Log
}  // namespace topics

namespace profiles {
constexpr const char* kParticipant = "usv_participant";
constexpr const char* kLatchedWriter = "usv_latched_writer";
constexpr const char* kLatchedReader = "usv_latched_reader";
constexpr const char* kViewWriter = "usv_view_writer";  // the planner's belief and route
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

// The usv_participant profile (discovery for a graph of processes that join at different
// times: see the XML), named `name`. Loads the embedded profiles if none are loaded yet.
// Throws std::runtime_error when the loaded profiles have no usv_participant.
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const std::string& name);

// Copies the usv_participant profile's discovery settings onto `qos`, for a participant
// that starts from other settings of its own (the recorder's transports, the player's
// factory default). Loads and throws as participant_qos().
void use_fast_discovery(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace usv::dds
