#pragma once
// Draws a chart with paths on it, for a person to look at (PNG).
#include <filesystem>
#include <string>
#include <vector>

#include "usv/core/grid.hpp"

namespace usv::chart_io {

struct DrawnPath {
  std::vector<core::Cell> cells;
  bool reached_goal = true;  // failed paths are drawn dashed-red at their end
  core::Cell goal;
  std::string label;
};

struct RenderOptions {
  int pixels_per_cell = 6;
  std::string title;
};

// Writes a PNG; throws std::runtime_error naming the path if it cannot be written.
void render_chart_png(const core::Grid& grid, const std::vector<DrawnPath>& paths,
                      const std::filesystem::path& out, const RenderOptions& options = {});

}  // namespace usv::chart_io
