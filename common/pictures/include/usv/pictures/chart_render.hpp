#pragma once
// Draws a chart with paths on it, for a person to look at (PNG): water, land and unknown
// cells, each path with its start (green disc), goal (gold star) and end by outcome (a
// green ring round the goal reached, a red cross for a collision, a purple one for leaving
// the chart, an orange square for a timeout); a legend, a scale bar in metres and, on a
// geo chart, edge ticks.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usv/chart_io/chart_info.hpp"
#include "usv/core/grid.hpp"

namespace usv::pictures {

struct DrawnPath {
  std::vector<core::Cell> cells;
  bool reached_goal = true;  // without an outcome: a failed path's end is a red cross
  core::Cell goal;
  std::string label;
  // "goal", "collision", "out_of_bounds", "timeout" (core::outcome_name): the path is
  // drawn in its outcome's colour and the legend counts them. Empty: a colour per path.
  std::string outcome;
};

// The largest picture drawn: 100 million pixels (300 MB of colour). A 4096-cell chart at the
// usual 6 pixels a cell would be 604 million, and --pixels-per-cell 1000 asked OpenCV for 43 GB.
constexpr long long kMaxPicturePixels = 100'000'000;

// Pixels a cell for a picture of width x height cells: `preferred`, or fewer (at least 1) where
// the picture would pass `max_pixels`.
int fitting_pixels_per_cell(int width, int height, int preferred,
                            long long max_pixels = kMaxPicturePixels);

// "" when `pixels_per_cell` draws width x height cells within `max_pixels`; else what is wrong,
// with the most that fits.
std::string picture_size_problem(int width, int height, int pixels_per_cell,
                                 long long max_pixels = kMaxPicturePixels);

struct RenderOptions {
  int pixels_per_cell = 0;  // 0: 6, fewer on a chart too large for that (fitting_pixels_per_cell)
  std::string title;
  // A geo chart's place on Earth: ticks in degrees along the left and bottom edges, where
  // the parallels and meridians cross them (on UTM grids too). Without it, only the scale bar.
  std::optional<chart_io::GeoBounds> geo;
};

// Writes a PNG; throws std::runtime_error naming the path if it cannot be written, and
// std::invalid_argument for a pixels_per_cell past kMaxPicturePixels.
void render_chart_png(const core::Grid& grid, const std::vector<DrawnPath>& paths,
                      const std::filesystem::path& out, const RenderOptions& options = {});

}  // namespace usv::pictures
