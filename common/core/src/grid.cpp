#include "usv/core/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace usv::core {

std::string to_string(const Cell& c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

Grid::Grid(int width, int height, double resolution_m, std::vector<std::int8_t> occupancy,
           double origin_x_m, double origin_y_m)
    : width_(width),
      height_(height),
      resolution_(resolution_m),
      origin_x_(origin_x_m),
      origin_y_(origin_y_m),
      occupancy_(std::move(occupancy)) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("grid size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(resolution_m > 0.0)) {
    throw std::invalid_argument("grid resolution must be positive, got " +
                                std::to_string(resolution_m));
  }
  if (occupancy_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("grid occupancy has " + std::to_string(occupancy_.size()) +
                                " values, expected width*height = " +
                                std::to_string(width * height));
  }
}

int Grid::water_cell_count() const {
  return static_cast<int>(std::count_if(occupancy_.begin(), occupancy_.end(), [](std::int8_t v) {
    return v >= 0 && v < kWaterBelow;
  }));
}

}  // namespace usv::core
