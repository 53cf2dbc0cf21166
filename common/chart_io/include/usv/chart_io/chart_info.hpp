#pragma once
// What `usv chart info` prints about a chart: its size, the water it offers a planner
// (share, connected areas under the motion rules), and, for a chart with a `geo` block,
// where it lies and how far its cells are from the square `resolution` they declare.
//
// The geo block (map_server ignores it) comes in two kinds:
//   degrees, as tools/make_gshhg_chart.sh writes it:
//     geo: {crs: EPSG:4326, west: W, east: E, south: S, north: N, width: NX, height: NY}
//   UTM, as `usv chart make` writes it (cells `resolution` metres square on the grid):
//     geo: {crs: EPSG:326zz | EPSG:327zz, x_min: E0, y_min: N0, width: NX, height: NY,
//           west: W, east: E, south: S, north: N}
//   x_min/y_min are the easting/northing of the grid's western/southern edge; W/E/S/N
//   the region asked for. Degrees west and south negative; width and height must match
//   the image.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "usv/chart_io/chart_loader.hpp"

namespace usv::chart_io {

struct GeoBounds {
  std::string crs;  // EPSG:4326 (lat/lon on WGS 84) or EPSG:326zz / 327zz (UTM)
  double west = 0.0, east = 0.0, south = 0.0, north = 0.0;
  int width = 0, height = 0;  // cells, as the image
  int utm_zone = 0;           // 1..60 on a UTM grid, 0 on a degree grid
  bool utm_north = true;
  double x_min_m = 0.0, y_min_m = 0.0;  // UTM only
  bool utm() const { return utm_zone > 0; }
};

// Reads the YAML's `geo` block; nullopt when there is none. Throws config::ConfigError
// naming the file and key for a bad one (unknown crs, W >= E, S >= N, latitudes beyond
// ±90, a size that disagrees with `expected_width` x `expected_height`, a UTM grid whose
// edges are more than 2,000 km off its zone's meridian or past a pole).
std::optional<GeoBounds> load_geo_bounds(const std::filesystem::path& yaml_path,
                                         int expected_width, int expected_height);

// A geo chart's true cell size on the WGS 84 ellipsoid, in metres. On a UTM grid the
// cells are square on the grid and differ from the ground only by UTM's scale factor
// (0.9996 on the central meridian, more away from it), which worst_deviation reports.
struct CellSizeOnEarth {
  double east_west_south_m = 0.0;   // along the southern edge
  double east_west_centre_m = 0.0;  // at the centre latitude
  double east_west_north_m = 0.0;   // along the northern edge
  double north_south_m = 0.0;       // at the centre latitude
  double worst_deviation = 0.0;     // largest |size / resolution - 1| of the four
};
CellSizeOnEarth cell_size_on_earth(const GeoBounds& geo, double resolution_m);

struct ChartInfo {
  std::string name, yaml_path, image_path;
  int width = 0, height = 0;
  double resolution_m = 0.0;
  long long water_cells = 0;
  double water_share = 0.0;
  std::vector<long long> water_areas;  // cells per connected water area, largest first
  std::optional<GeoBounds> geo;
  std::optional<CellSizeOnEarth> cell_size;
  // Set when the cells on earth are more than kResolutionWarning off the declared
  // resolution: every distance, radar range in cells and path length follows `resolution`,
  // so a wrong one is wrong everywhere. Said, not refused: the chart is still a grid.
  std::optional<std::string> resolution_warning;
};
constexpr double kResolutionWarning = 0.10;  // the shipped degree grids are within 0.84 %

// ChartInfo::resolution_warning for a chart already loaded (`grid` from `yaml_path`), for the
// verbs that run on it (eval, suite, train); nullopt without a geo block or within
// kResolutionWarning. Throws what load_geo_bounds throws.
std::optional<std::string> resolution_warning(const std::filesystem::path& yaml_path, int width,
                                              int height, double resolution_m);

// Loads the chart and measures it; throws what load_chart and load_geo_bounds throw.
ChartInfo describe_chart(const std::filesystem::path& yaml_path);

std::string format_chart_info(const ChartInfo& info);  // the lines `usv chart info` prints
nlohmann::json to_json(const ChartInfo& info);

}  // namespace usv::chart_io
