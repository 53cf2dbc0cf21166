#pragma once
// Where a chart's cells are on Earth: cell centres to latitude/longitude and back, for a
// chart whose YAML has a geo block (degree grids, and UTM grids through PROJ).
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "usv/chart_io/chart_info.hpp"
#include "usv/core/grid.hpp"

namespace usv::geo {

struct LatLon {
  double lat = 0.0;  // degrees north
  double lon = 0.0;  // degrees east
};

// A position that is not on the chart, or a chart that is not geo-referenced.
class GeoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// lon/lat on WGS 84 to and from one UTM zone (EPSG:326zz / 327zz) through PROJ, in
// (x = lon or easting, y = lat or northing) order, in place.
class UtmProjection {
 public:
  explicit UtmProjection(int epsg);
  ~UtmProjection();
  UtmProjection(const UtmProjection&) = delete;
  UtmProjection& operator=(const UtmProjection&) = delete;
  void to_utm(std::vector<double>& x, std::vector<double>& y) const;
  void to_lon_lat(std::vector<double>& x, std::vector<double>& y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class GeoReference {
 public:
  // `chart_name` names the chart in errors. Grid cell (0, 0) is the south-west corner.
  GeoReference(const chart_io::GeoBounds& bounds, double resolution_m, std::string chart_name);
  ~GeoReference();
  GeoReference(GeoReference&&) noexcept;

  // Longitudes in [-180, 180), also on a chart across the antimeridian.
  LatLon cell_centre(core::Cell cell) const;
  std::vector<LatLon> cell_centres(const std::vector<core::Cell>& cells) const;
  // The cell holding `position`; throws GeoError naming it and the chart's bounds if it
  // is off the chart.
  core::Cell cell_at(LatLon position) const;
  // Where `position` is on the grid in cells from the south-west corner, fractional and
  // possibly off the chart (cell (x, y) spans [x, x + 1) x [y, y + 1)).
  std::pair<double, double> grid_position(LatLon position) const;
  const chart_io::GeoBounds& bounds() const { return bounds_; }

 private:
  chart_io::GeoBounds bounds_;
  double resolution_m_;
  std::string chart_name_;
  std::unique_ptr<UtmProjection> utm_;  // UTM charts only
};

// The chart's geo reference; throws GeoError if its YAML has no geo block.
GeoReference load_geo_reference(const std::string& chart_yaml, const core::Grid& grid);

}  // namespace usv::geo
