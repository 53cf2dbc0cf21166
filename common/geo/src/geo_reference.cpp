#include "usv/geo/geo_reference.hpp"

#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>

namespace usv::geo {

struct UtmProjection::Impl {
  OGRSpatialReference wgs84, utm;
  std::unique_ptr<OGRCoordinateTransformation> forward, inverse;
};

UtmProjection::UtmProjection(int epsg) : impl_(std::make_unique<Impl>()) {
  impl_->wgs84.importFromEPSG(4326);
  impl_->wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (impl_->utm.importFromEPSG(epsg) != OGRERR_NONE) {
    throw GeoError("PROJ does not know EPSG:" + std::to_string(epsg) + " (is proj-data installed?)");
  }
  impl_->utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  impl_->forward.reset(OGRCreateCoordinateTransformation(&impl_->wgs84, &impl_->utm));
  impl_->inverse.reset(OGRCreateCoordinateTransformation(&impl_->utm, &impl_->wgs84));
  if (!impl_->forward || !impl_->inverse) {
    throw GeoError("PROJ cannot transform between EPSG:4326 and EPSG:" + std::to_string(epsg));
  }
}

UtmProjection::~UtmProjection() = default;

namespace {
void transform(OGRCoordinateTransformation& t, std::vector<double>& x, std::vector<double>& y) {
  if (x.size() != y.size()) throw GeoError("transform: x and y differ in length");
  if (!x.empty() && !t.Transform(static_cast<int>(x.size()), x.data(), y.data())) {
    throw GeoError("PROJ failed to transform a point");
  }
}

std::string degrees(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}
}  // namespace

void UtmProjection::to_utm(std::vector<double>& x, std::vector<double>& y) const { transform(*impl_->forward, x, y); }
void UtmProjection::to_lon_lat(std::vector<double>& x, std::vector<double>& y) const { transform(*impl_->inverse, x, y); }

GeoReference::GeoReference(const chart_io::GeoBounds& bounds, double resolution_m, std::string chart_name)
    : bounds_(bounds), resolution_m_(resolution_m), chart_name_(std::move(chart_name)) {
  if (bounds_.utm()) utm_ = std::make_unique<UtmProjection>((bounds_.utm_north ? 32600 : 32700) + bounds_.utm_zone);
}

GeoReference::~GeoReference() = default;
GeoReference::GeoReference(GeoReference&&) noexcept = default;

std::vector<LatLon> GeoReference::cell_centres(const std::vector<core::Cell>& cells) const {
  std::vector<double> x, y;
  x.reserve(cells.size());
  y.reserve(cells.size());
  for (const auto& c : cells) {
    if (utm_) {
      x.push_back(bounds_.x_min_m + (c.x + 0.5) * resolution_m_);
      y.push_back(bounds_.y_min_m + (c.y + 0.5) * resolution_m_);
    } else {
      x.push_back(bounds_.west + (c.x + 0.5) * (bounds_.east - bounds_.west) / bounds_.width);
      y.push_back(bounds_.south + (c.y + 0.5) * (bounds_.north - bounds_.south) / bounds_.height);
    }
  }
  if (utm_) utm_->to_lon_lat(x, y);
  std::vector<LatLon> out;
  out.reserve(cells.size());
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back({y[i], x[i] >= 180.0 ? x[i] - 360.0 : x[i]});  // [-180, 180), as GPX requires
  return out;
}

LatLon GeoReference::cell_centre(core::Cell cell) const { return cell_centres({cell}).front(); }

std::pair<double, double> GeoReference::grid_position(LatLon p) const {
  double gx, gy;
  if (utm_) {
    std::vector<double> x{p.lon}, y{p.lat};
    utm_->to_utm(x, y);
    gx = (x[0] - bounds_.x_min_m) / resolution_m_;
    gy = (y[0] - bounds_.y_min_m) / resolution_m_;
  } else {
    double lon = p.lon;
    if (bounds_.east > 180.0 && lon < bounds_.west) lon += 360.0;
    gx = (lon - bounds_.west) / (bounds_.east - bounds_.west) * bounds_.width;
    gy = (p.lat - bounds_.south) / (bounds_.north - bounds_.south) * bounds_.height;
  }
  return {gx, gy};
}

core::Cell GeoReference::cell_at(LatLon p) const {
  const auto [gx, gy] = grid_position(p);
  // Checked in double before the conversion: a position far off the chart (or NaN) does not
  // fit an int, and converting it would be undefined.
  if (!(gx >= 0 && gy >= 0 && gx < bounds_.width && gy < bounds_.height)) {
    throw GeoError("position " + degrees(p.lat) + ", " + degrees(p.lon) + " (lat, lon) is off the chart " + chart_name_ +
                   ", which spans " + degrees(bounds_.south) + " to " + degrees(bounds_.north) + " N and " +
                   degrees(bounds_.west) + " to " + degrees(bounds_.east) + " E");
  }
  return {static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy))};
}

GeoReference load_geo_reference(const std::string& chart_yaml, const core::Grid& grid) {
  auto bounds = chart_io::load_geo_bounds(chart_yaml, grid.width(), grid.height());
  if (!bounds) {
    throw GeoError(chart_yaml + ": the chart has no geo block, so its cells have no latitude and longitude "
                   "(make one with usv chart make)");
  }
  return GeoReference(*bounds, grid.resolution(), chart_yaml);
}

}  // namespace usv::geo
