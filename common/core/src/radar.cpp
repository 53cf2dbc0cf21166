#include "usv/core/radar.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace usv::core {

std::string radar_window_problem(const RadarConfig& config, double resolution_m) {
  const double cells = std::floor(config.range_m / resolution_m + 1e-9);
  if (cells <= kMaxRadarHalfCells) return "";  // as a double: beyond int the cast is undefined
  char text[200];
  std::snprintf(text, sizeof text,
                "%g m is %g cells of %g m; a radar sees at most %d cells each way", config.range_m,
                cells, resolution_m, kMaxRadarHalfCells);
  return text;
}

int radar_half_size(const RadarConfig& config, double resolution_m) {
  if (const auto problem = radar_window_problem(config, resolution_m); !problem.empty())
    throw std::invalid_argument("radar.range_m: " + problem);
  // The small epsilon keeps a radius of exactly k cells from flooring to k - 1.
  return static_cast<int>(std::floor(config.range_m / resolution_m + 1e-9));
}

std::string radar_coverage_warning(const RadarConfig& config, double resolution_m) {
  const double diagonal_m = resolution_m * std::sqrt(2.0);
  if (config.range_m + 1e-9 >= diagonal_m) return "";
  const bool sees_sides = config.range_m + 1e-9 >= resolution_m;
  char text[320];
  std::snprintf(
      text, sizeof text,
      "radar range_m %.0f is shorter than %s on cells of %.0f m: the radar cannot see %s, "
      "so a planner that steers by it can move into land it has not seen (%.0f m or more "
      "covers every move)",
      config.range_m, sees_sides ? "a diagonal move" : "one move", resolution_m,
      sees_sides ? "the diagonal neighbours" : "any neighbour", std::ceil(diagonal_m));
  return text;
}

void radar_scan_into(const Grid& grid, Cell centre, const RadarConfig& config, RadarImage& out) {
  const int h = radar_half_size(config, grid.resolution());
  const int side = 2 * h + 1;
  out.half_size = h;
  out.cells.resize(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  const double r_cells = config.range_m / grid.resolution();
  const double r2 = r_cells * r_cells + 1e-9;
  std::size_t i = 0;
  for (int dy = -h; dy <= h; ++dy) {
    for (int dx = -h; dx <= h; ++dx, ++i) {
      if (dx * dx + dy * dy > r2) {
        out.cells[i] = kUnknown;
        continue;
      }
      const Cell c{centre.x + dx, centre.y + dy};
      if (!grid.in_bounds(c)) {
        out.cells[i] = config.off_chart_as_obstacle ? kOccupied : kUnknown;
      } else {
        out.cells[i] = grid.is_water(c) ? kFree : kOccupied;
      }
    }
  }
}

RadarImage radar_scan(const Grid& grid, Cell centre, const RadarConfig& config) {
  RadarImage image;
  radar_scan_into(grid, centre, config, image);
  return image;
}

}  // namespace usv::core
