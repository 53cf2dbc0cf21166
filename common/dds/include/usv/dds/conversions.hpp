#pragma once
// Messages <-> the core's types. Observations are rebuilt from the integer fields
// (cells, radar values), never from the float ones, so a planner over DDS sees
// exactly what it sees in process.
#include <vector>

#include "geometry_msgs/msg/PoseStamped.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Path.h"
#include "usv/core/episode.hpp"
#include "usv/core/grid.hpp"
#include "usv_msgs/msg/EpisodeEvent.h"
#include "usv_msgs/msg/RadarScan.h"
#include "usv_msgs/msg/UsvState.h"

namespace usv::dds {

nav_msgs::msg::OccupancyGrid to_occupancy_grid(const core::Grid& grid, double origin_yaw);
// Throws std::invalid_argument for a message whose data size is not width*height.
core::Grid from_occupancy_grid(const nav_msgs::msg::OccupancyGrid& msg);

geometry_msgs::msg::Pose cell_pose(const core::Grid& grid, core::Cell c);
geometry_msgs::msg::PoseStamped cell_pose_stamped(const core::Grid& grid, core::Cell c);
nav_msgs::msg::Path to_path(const core::Grid& grid, const std::vector<core::Cell>& cells);

usv_msgs::msg::UsvState to_state(const core::Grid& grid, const core::Observation& obs,
                                 std::uint32_t episode);
usv_msgs::msg::RadarScan to_radar(const core::Grid& grid, const core::Observation& obs,
                                  double range_m, std::uint32_t episode);
// Fills `obs` from a state and the radar scan of the same step.
void to_observation(const usv_msgs::msg::UsvState& state, const usv_msgs::msg::RadarScan& radar,
                    double resolution_m, core::Observation& obs);

}  // namespace usv::dds
