#pragma once
// The 360-degree radar: every cell whose centre lies within the radius of the USV's
// cell centre, as a square image centred on the USV.
#include <cstdint>
#include <string>
#include <vector>

#include "usv/core/grid.hpp"

namespace usv::core {

struct RadarConfig {
  double range_m = 153.0;  // the paper's experiments: 153 m, about 1.5 cells of 102 m
  // Cells beyond the chart's edge read as obstacles: the edge ends the episode like
  // land does, so a planner should see it coming.
  bool off_chart_as_obstacle = true;
};

// The widest radar window, cells each way from the USV (a side of 8193: as many cells as the
// largest chart). Farther, one scan asked for more memory than the machine has (range_m 1e9 on
// 102 m cells: std::bad_alloc, naming nothing).
constexpr int kMaxRadarHalfCells = 4096;

// "" when the window fits kMaxRadarHalfCells, else what is wrong ("1e+06 m is 9803 cells of
// 102 m; a radar sees at most 4096 cells each way").
std::string radar_window_problem(const RadarConfig& config, double resolution_m);

// Half the window's side in cells: floor(range / resolution). Throws std::invalid_argument
// ("radar.range_m: " and the problem above) past kMaxRadarHalfCells.
int radar_half_size(const RadarConfig& config, double resolution_m);

// "" when the radar sees every cell one move away (range >= the diagonal, resolution * sqrt 2);
// otherwise a sentence saying which moves go blind and what range would cover them. With a
// shorter radar a planner that steers by it can move into land it could not see, so every
// tool that pairs a scenario with a chart warns with this (a chart of coarser cells given to a
// scenario written for finer ones is the usual cause).
std::string radar_coverage_warning(const RadarConfig& config, double resolution_m);

// Window of (2h+1)^2 cells around the USV, laid out like an OccupancyGrid: index =
// (dy + h) * side + (dx + h), dy growing north. kFree, kOccupied, or kUnknown for the
// corners beyond the radius.
struct RadarImage {
  int half_size = 0;
  std::vector<std::int8_t> cells;
  int side() const { return 2 * half_size + 1; }
  std::int8_t at(int dx, int dy) const {
    return cells[static_cast<std::size_t>((dy + half_size) * side() + (dx + half_size))];
  }
};

RadarImage radar_scan(const Grid& grid, Cell centre, const RadarConfig& config);
// Same as radar_scan, into a reused image (no allocation once sized).
void radar_scan_into(const Grid& grid, Cell centre, const RadarConfig& config, RadarImage& out);

}  // namespace usv::core
