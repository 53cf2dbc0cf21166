#include "usv/dds/conversions.hpp"

#include <cmath>
#include <stdexcept>

#include "usv/dds/ros_time.hpp"

namespace usv::dds {

namespace {
geometry_msgs::msg::Quaternion yaw_quaternion(double yaw) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(yaw / 2));
  q.w(std::cos(yaw / 2));
  return q;
}

std_msgs::msg::Header header(const char* frame) {
  std_msgs::msg::Header h;
  h.stamp(now_msg());
  h.frame_id(frame);
  return h;
}
}  // namespace

nav_msgs::msg::OccupancyGrid to_occupancy_grid(const core::Grid& grid, double origin_yaw) {
  nav_msgs::msg::OccupancyGrid msg;
  msg.header(header("map"));
  auto& info = msg.info();
  info.map_load_time(msg.header().stamp());
  info.resolution(static_cast<float>(grid.resolution()));
  info.width(static_cast<std::uint32_t>(grid.width()));
  info.height(static_cast<std::uint32_t>(grid.height()));
  info.origin().position().x(grid.origin_x());
  info.origin().position().y(grid.origin_y());
  info.origin().position().z(0.0);
  info.origin().orientation(yaw_quaternion(origin_yaw));
  msg.data(grid.occupancy());
  return msg;
}

core::Grid from_occupancy_grid(const nav_msgs::msg::OccupancyGrid& msg) {
  const auto& info = msg.info();
  const std::size_t expected = static_cast<std::size_t>(info.width()) * info.height();
  if (info.width() == 0 || info.height() == 0 || msg.data().size() != expected) {
    throw std::invalid_argument("occupancy grid " + std::to_string(info.width()) + "x" +
                                std::to_string(info.height()) + " carries " +
                                std::to_string(msg.data().size()) + " cells");
  }
  return core::Grid(static_cast<int>(info.width()), static_cast<int>(info.height()),
                    info.resolution(), msg.data(), info.origin().position().x(),
                    info.origin().position().y());
}

geometry_msgs::msg::Pose cell_pose(const core::Grid& grid, core::Cell c) {
  geometry_msgs::msg::Pose p;
  p.position().x(grid.centre_x(c));
  p.position().y(grid.centre_y(c));
  p.position().z(0.0);
  p.orientation(yaw_quaternion(0.0));
  return p;
}

geometry_msgs::msg::PoseStamped cell_pose_stamped(const core::Grid& grid, core::Cell c) {
  geometry_msgs::msg::PoseStamped p;
  p.header(header("map"));
  p.pose(cell_pose(grid, c));
  return p;
}

nav_msgs::msg::Path to_path(const core::Grid& grid, const std::vector<core::Cell>& cells) {
  nav_msgs::msg::Path path;
  path.header(header("map"));
  for (const auto& c : cells) {
    auto pose = cell_pose_stamped(grid, c);
    pose.header(path.header());
    path.poses().push_back(pose);
  }
  return path;
}

usv_msgs::msg::UsvState to_state(const core::Grid& grid, const core::Observation& obs,
                                 std::uint32_t episode) {
  usv_msgs::msg::UsvState s;
  s.header(header("map"));
  s.episode(episode);
  s.step(static_cast<std::uint32_t>(obs.step));
  s.cell_x(obs.position.x);
  s.cell_y(obs.position.y);
  s.pose(cell_pose(grid, obs.position));
  s.goal_x(obs.goal.x);
  s.goal_y(obs.goal.y);
  s.step_limit(static_cast<std::uint32_t>(obs.step_limit));
  std::uint8_t allowed = 0;
  for (int i = 0; i < core::kActionCount; ++i) allowed |= obs.allowed[i] ? (1u << i) : 0u;
  s.allowed_moves(allowed);
  return s;
}

usv_msgs::msg::RadarScan to_radar(const core::Grid& grid, const core::Observation& obs,
                                  double range_m, std::uint32_t episode) {
  usv_msgs::msg::RadarScan r;
  r.header(header("map"));
  r.episode(episode);
  r.step(static_cast<std::uint32_t>(obs.step));
  r.range_m(static_cast<float>(range_m));
  const int h = obs.radar.half_size;
  auto& info = r.info();
  info.map_load_time(r.header().stamp());
  info.resolution(static_cast<float>(grid.resolution()));
  info.width(static_cast<std::uint32_t>(obs.radar.side()));
  info.height(static_cast<std::uint32_t>(obs.radar.side()));
  info.origin().position().x(grid.origin_x() + (obs.position.x - h) * grid.resolution());
  info.origin().position().y(grid.origin_y() + (obs.position.y - h) * grid.resolution());
  info.origin().orientation(yaw_quaternion(0.0));
  r.data(obs.radar.cells);
  r.goal_distance_m(static_cast<float>(obs.goal_distance_cells * grid.resolution()));
  r.goal_direction_rad(static_cast<float>(obs.goal_direction_rad));
  return r;
}

void to_observation(const usv_msgs::msg::UsvState& state, const usv_msgs::msg::RadarScan& radar,
                    double resolution_m, core::Observation& obs) {
  obs.position = {state.cell_x(), state.cell_y()};
  obs.goal = {state.goal_x(), state.goal_y()};
  obs.step = static_cast<int>(state.step());
  obs.step_limit = static_cast<int>(state.step_limit());
  obs.resolution_m = resolution_m;
  const int side = static_cast<int>(radar.info().width());
  if (side <= 0 || side % 2 == 0 || radar.info().height() != radar.info().width() ||
      radar.data().size() != static_cast<std::size_t>(side) * side) {
    throw std::invalid_argument("radar scan is not an odd square image: " +
                                std::to_string(radar.info().width()) + "x" +
                                std::to_string(radar.info().height()) + " with " +
                                std::to_string(radar.data().size()) + " cells");
  }
  obs.radar.half_size = side / 2;
  obs.radar.cells = radar.data();
  // Recomputed from cells exactly as core::Episode does, not read from the floats.
  obs.goal_distance_cells = core::cell_distance(obs.position, obs.goal);
  obs.goal_direction_rad = std::atan2(static_cast<double>(obs.goal.y - obs.position.y),
                                      static_cast<double>(obs.goal.x - obs.position.x));
  for (int i = 0; i < core::kActionCount; ++i) obs.allowed[i] = (state.allowed_moves() >> i) & 1u;
}

}  // namespace usv::dds
