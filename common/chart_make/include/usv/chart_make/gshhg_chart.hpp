#pragma once
// Real charts of any coast from the GSHHG full-resolution shoreline (Debian `gmt` +
// `gmt-gshhg-full`), on a UTM grid so that every cell is `cell_m` metres square:
//
//   1. the region, W/E/S/N in degrees, is projected to the UTM zone of its centre
//      (EPSG:326zz north of the equator, 327zz south) and the grid covers its bounding
//      box, snapped to whole cells;
//   2. GMT's `grdlandmask` rasterises the shoreline in degrees, four times finer than a
//      cell, over the lat/lon box that holds the grid (in tiles, several at once: a
//      large box takes GMT much longer in one piece than in many);
//   3. each cell takes the land/water value of the fine pixel under its centre (the
//      pixel registration grdlandmask itself uses), found through GDAL/PROJ's inverse
//      UTM;
//   4. the chart is written as map_server YAML + PNG with a `geo` block that keeps the
//      projection and the grid's place in it (see chart_io/chart_info.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::chart_make {

// A region, a cell size or a grid that cannot be made; the message names the value.
class ChartMakeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Stopped by MaskOptions::stop_requested (Ctrl-C): the GMT runs are ended and nothing is left.
class ChartMakeInterrupted : public ChartMakeError {
 public:
  using ChartMakeError::ChartMakeError;
};

struct Region {
  double west = 0.0, east = 0.0, south = 0.0, north = 0.0;  // degrees, west/south negative
};

// Parses "W/E/S/N" (GMT's -R order), longitudes in -180..180 or 0..360. A region across
// the antimeridian (179.5/-179.5 or 179.5/180.5) comes back with east past 180, west in
// [-180, 180). Rejects a pole, or a region beyond UTM's 80°S–84°N.
Region parse_region(const std::string& text);

// West and east (each already in [-180, 360]) as a Region keeps them: 0-360 longitudes
// west of 180 are moved to -180..180, and west east of east is taken as a span across the
// antimeridian when that span is at most 180° (east then passes 180). A span that is still
// empty (west >= east) is left for the caller to refuse.
void normalise_longitude_span(double& west, double& east);

struct UtmGrid {
  int zone = 0;          // 1..60
  bool north = true;     // hemisphere of the region's centre
  int epsg = 0;          // 32600 + zone or 32700 + zone
  double x_min_m = 0.0;  // easting of the western edge
  double y_min_m = 0.0;  // northing of the southern edge
  double cell_m = 0.0;
  int width = 0, height = 0;
};

// The widest region, in degrees of longitude, that one UTM grid covers (15° each side of its
// central meridian, where a cell covers at most 3.5 % less ground than its nominal size).
constexpr double kMaxLongitudeSpan = 30.0;

// The UTM grid that covers `region` with square cells of `cell_m` metres. Throws for a
// region wider than kMaxLongitudeSpan, a cell size that is not positive, or a grid of fewer
// than 2 or more than `max_cells` cells along a side (the message gives the size it would have).
UtmGrid plan_utm_grid(const Region& region, double cell_m, int max_cells_per_side = 4096);

struct LandMask {
  UtmGrid grid;
  Region region;
  std::vector<std::uint8_t> land;  // width * height, row 0 the northern edge; 1 = land
  double land_share() const;
};

// How the fine mask is made; the mask is the same whatever these are.
struct MaskOptions {
  int jobs = 1;  // grdlandmask runs at once
  long long tile_pixels =
      1024;  // fine pixels along a tile's side (the fastest on the Aegean at 50 m)
  // After each tile (and once with 0 before the first): tiles done, tiles in all.
  std::function<void(int done, int total)> on_tile;
  // Asked every 20 ms while GMT runs; true ends the runs, removes their files and throws
  // ChartMakeInterrupted.
  std::function<bool()> stop_requested;
};

// Runs grdlandmask (needs `gmt` on PATH and the full-resolution GSHHG data) and samples
// it onto `grid`. Throws ChartMakeError naming what is missing or what GMT said.
LandMask make_land_mask(const Region& region, const UtmGrid& grid, const MaskOptions& options = {});

// Writes NAME.png and NAME.yaml (`yaml_path` names the YAML; the PNG goes beside it).
// `source` says in the YAML's first comment what the land came from.
void write_chart(const LandMask& mask, const std::filesystem::path& yaml_path, const std::string& command_line,
                 const std::string& source = "GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask)");

}  // namespace usv::chart_make
