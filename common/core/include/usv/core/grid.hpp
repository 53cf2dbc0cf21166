#pragma once
// The chart as the planners and the simulator see it: a grid of cells, each water
// or not, with the nav_msgs/OccupancyGrid conventions.
//
// Conventions (pinned by tests):
//   cell (x, y): x = column from the west edge, y = row from the south edge;
//   index = y * width + x (row 0 of an image is the northern row, so image row r
//   is y = height - 1 - r);
//   cell centre in metres: origin + (x + 0.5, y + 0.5) * resolution.
#include <cstdint>
#include <string>
#include <vector>

namespace usv::core {

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

std::string to_string(const Cell& c);  // "(x, y)"

// Occupancy values as in nav_msgs/OccupancyGrid.
constexpr std::int8_t kFree = 0;
constexpr std::int8_t kOccupied = 100;
constexpr std::int8_t kUnknown = -1;

// A cell is navigable water when its occupancy is known and below this value. In
// a trinary chart that means exactly "free"; a scale chart's in-between values
// count as water when they are nearer free than occupied.
constexpr std::int8_t kWaterBelow = 50;

class Grid {
 public:
  Grid() = default;
  // occupancy has width * height values, index = y * width + x.
  Grid(int width, int height, double resolution_m, std::vector<std::int8_t> occupancy,
       double origin_x_m = 0.0, double origin_y_m = 0.0);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  const std::vector<std::int8_t>& occupancy() const { return occupancy_; }

  bool in_bounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cell_at(int index) const { return {index % width_, index / width_}; }
  std::int8_t value(Cell c) const { return occupancy_[static_cast<std::size_t>(index(c))]; }
  // In bounds and navigable: off-chart cells are never water.
  bool is_water(Cell c) const {
    if (!in_bounds(c)) return false;
    const std::int8_t v = value(c);
    return v >= 0 && v < kWaterBelow;
  }
  int water_cell_count() const;

  // Centre of a cell in the map frame, metres.
  double centre_x(Cell c) const { return origin_x_ + (c.x + 0.5) * resolution_; }
  double centre_y(Cell c) const { return origin_y_ + (c.y + 0.5) * resolution_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<std::int8_t> occupancy_;
};

}  // namespace usv::core
