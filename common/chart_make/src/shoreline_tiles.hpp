#pragma once
// The fine shoreline mask in tiles: GMT's grdlandmask takes time that grows faster than the
// area it covers (a 2° x 1.4° box of the Aegean at 12.5 m pixels: 376 s in one run, 78 s as
// tiles of 2048 pixels one at a time), so a large mask is made as tiles, several GMT processes
// at once (40 s as tiles of 1024, two at a time), and put together. Every pixel is rasterised on its own, so the mask does not depend on the
// tiling or on how many run at once (tests/chart_make compare them).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "usv/chart_make/gshhg_chart.hpp"

namespace usv::chart_make::detail {

// A pixel-registered lat/lon grid: `columns` x `rows` pixels over the box, row 0 the north.
struct FineGrid {
  double west = 0.0, east = 0.0, south = 0.0, north = 0.0;  // degrees, as GMT is given them
  long long columns = 0, rows = 0;
  double dlon() const { return (east - west) / static_cast<double>(columns); }
  double dlat() const { return (north - south) / static_cast<double>(rows); }
};

// One grdlandmask run per tile of at most options.tile_pixels a side, options.jobs at once,
// in folders under `work_dir`; 1 = land, row-major over the whole grid. Throws
// ChartMakeError with GMT's log when a run fails.
std::vector<std::uint8_t> rasterise_shoreline(const std::filesystem::path& gmt, const FineGrid& grid,
                                              const MaskOptions& options,
                                              const std::filesystem::path& work_dir);

}  // namespace usv::chart_make::detail
