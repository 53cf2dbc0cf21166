#pragma once
// Charts from what GDAL/OGR can read: rasters (GeoTIFF, netCDF masks), vectors (GeoJSON,
// Shapefile, GeoPackage) and S-57 ENC cells (.000 with their .001+ updates), on the
// same UTM grid of square cells as `usv chart make` (chart_make::plan_utm_grid: the zone
// of the region's centre) and written by chart_make::write_chart, so `usv chart info`,
// `render` and every loader read them.
//
// What becomes an obstacle cell:
//   raster  the value of the pixel under the cell centre is above `raster_threshold`
//           (default 0: any nonzero value is land); nodata and cells the raster does not
//           cover are obstacles (unknown is not water); a netCDF grid without a CRS but
//           with CF axes in degrees_east/degrees_north (GMT's masks) is read as WGS 84;
//   vector  a cell whose centre lies in a polygon of the layer (every layer when none is
//           named); points and lines are ignored (land is an area);
//   S-57    land: LNDARE (centre rule); hazards: OBSTRN, WRECKS, UWTROC, every cell they
//           touch (GDAL's ALL_TOUCHED), so a point hazard takes at least its cell;
//           with a draft: DEPARE and DRGARE whose DRVAL1 (shoalest depth) is below
//           draft + safety depth, or unknown, UNSARE, and soundings (SOUNDG, read with
//           SPLIT_MULTIPOINT and ADD_SOUNDG_DEPTH) shallower than that, their cell;
//           coverage: where the cell has M_COVR areas with CATCOV = 1, a cell outside all
//           of them is unknown and so an obstacle. Updates .001, .002, ... beside the
//           base cell are applied by GDAL (UPDATES=APPLY).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "usv/chart_make/gshhg_chart.hpp"

namespace usv::chart_import {

// A source, layer, box or cell size that cannot make a chart; the message names it.
class ChartImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses "W,S,E,N" in degrees (GDAL's -spat / ogr2ogr order), longitudes in -180..180 or
// 0..360. A box across the antimeridian (179.5,S,-179.5,N or 179.5,S,180.5,N) comes back
// with east past 180, as chart_make::parse_region gives it. Rejects a box reaching a pole
// or beyond UTM's 80°S–84°N.
chart_make::Region parse_bbox(const std::string& text);

struct ImportOptions {
  std::filesystem::path source;
  std::optional<double> cell_m;  // default: the raster's pixel, or 1/500 of the longer side
  std::optional<chart_make::Region> bbox;  // default: the data's extent
  std::optional<double> draft_m;           // S-57 only: depth limit = draft + safety depth
  double safety_depth_m = 0.0;
  std::string layer;              // vector / S-57: only this layer is land
  double raster_threshold = 0.0;  // raster: land where value > threshold
  int max_cells_per_side = 4096;
};

enum class SourceKind { kRaster, kVector, kS57 };

struct ImportSummary {
  SourceKind kind = SourceKind::kVector;
  int land_features = 0;        // polygons (vector), LNDARE (S-57)
  int depth_areas = 0;          // DEPARE + DRGARE read
  int shallow_depth_areas = 0;  // of those, shallower than the limit (or unknown)
  int soundings = 0;
  int shallow_soundings = 0;
  int hazards = 0;          // OBSTRN + WRECKS + UWTROC
  int coverage_areas = 0;   // M_COVR with CATCOV = 1
  int updates_applied = 0;  // .001+ files found beside an S-57 base cell
};

// Reads the source and rasterises it onto the UTM grid of the box. Throws
// ChartImportError naming the source (and layer, box or cell) for anything it cannot use.
chart_make::LandMask import_chart(const ImportOptions& options, ImportSummary* summary = nullptr);

}  // namespace usv::chart_import
