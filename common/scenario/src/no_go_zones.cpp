#include "usv/scenario/no_go_zones.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "usv/geo/geo_reference.hpp"

namespace usv::scenario {

std::vector<NoGoZone> read_no_go_zones(const config::ConfigNode& node) {
  std::vector<NoGoZone> zones;
  const auto list = node.elements("no_go_zones");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& z = list[i];
    if (!z.is_map())
      z.fail("", "expected a zone {name: .., polygon: [...]}, found " +
                     config::describe_value(z.yaml()));
    z.allow_only({"name", "polygon"});
    NoGoZone zone;
    zone.key = "no_go_zones[" + std::to_string(i) + "]";
    if (z.has("name")) zone.key += " (" + z.required<std::string>("name") + ")";
    const auto vertices = z.elements("polygon");
    if (vertices.size() < 3) {
      z.fail("polygon", "a zone needs at least 3 vertices, got " + std::to_string(vertices.size()));
    }
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const auto& v = vertices[k];
      const bool lat_lon = v.is_map();
      if (k == 0) zone.lat_lon = lat_lon;
      if (lat_lon != zone.lat_lon) {
        v.fail("",
               "mixes {lat, lon} and [x, y] metres in one polygon; give every vertex the same way");
      }
      if (lat_lon) {
        v.allow_only({"lat", "lon"});
        const double lat = v.required<double>("lat"), lon = v.required<double>("lon");
        if (!(lat >= -90 && lat <= 90)) v.fail("lat", "a latitude must be in [-90, 90]");
        if (!(lon >= -180 && lon <= 360)) v.fail("lon", "a longitude must be in [-180, 360]");
        zone.vertices.emplace_back(lat, lon);
      } else {
        if (!v.yaml().IsSequence()) {
          v.fail("", "expected a vertex {lat: .., lon: ..} or [x, y] in metres, found " +
                         config::describe_value(v.yaml()));
        }
        const auto xy = v.as<std::vector<double>>();
        if (xy.size() != 2 || !std::isfinite(xy[0]) || !std::isfinite(xy[1])) {
          v.fail("", "expected [x, y] in metres, got " + std::to_string(xy.size()) + " numbers");
        }
        zone.vertices.emplace_back(xy[0], xy[1]);
      }
    }
    zones.push_back(std::move(zone));
  }
  return zones;
}

core::Grid burn_no_go_zones(const core::Grid& chart, const std::vector<NoGoZone>& zones,
                            const std::string& chart_yaml, const std::string& where) {
  if (zones.empty()) return chart;
  std::optional<geo::GeoReference> georef;
  auto occupancy = chart.occupancy();
  for (const auto& zone : zones) {
    // The polygon in cells from the south-west corner.
    std::vector<std::pair<double, double>> poly;
    if (zone.lat_lon && !georef) {
      try {
        georef.emplace(geo::load_geo_reference(chart_yaml, chart));
      } catch (const geo::GeoError& e) {
        throw config::ConfigError(where, zone.key,
                                  std::string("a polygon in lat/lon needs a geo chart: ") + e.what());
      }
    }
    for (const auto& [a, b] : zone.vertices) {
      poly.push_back(zone.lat_lon ? georef->grid_position({a, b})
                                  : std::pair{(a - chart.origin_x()) / chart.resolution(),
                                              (b - chart.origin_y()) / chart.resolution()});
    }
    double x0 = poly[0].first, x1 = x0, y0 = poly[0].second, y1 = y0;
    for (const auto& [x, y] : poly) {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    // Clamped before the conversion: a vertex at 1e300 m is finite, but beyond int.
    auto cell = [](double v, int size) {
      return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size)));
    };
    const int cx0 = std::max(0, cell(std::floor(x0), chart.width())),
              cx1 = std::min(chart.width() - 1, cell(std::ceil(x1), chart.width()));
    const int cy0 = std::max(0, cell(std::floor(y0), chart.height())),
              cy1 = std::min(chart.height() - 1, cell(std::ceil(y1), chart.height()));
    int burnt = 0;
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) {
        const double px = cx + 0.5, py = cy + 0.5;
        bool inside = false;
        for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
          const auto& [xi, yi] = poly[i];
          const auto& [xj, yj] = poly[j];
          // In long double: with vertices far off the chart (1e300 m) the product overflowed a
          // double, and a zone round the whole chart held no cell centre.
          using L = long double;
          if ((yi > py) != (yj > py) && px < (L(xj) - xi) * (L(py) - yi) / (L(yj) - yi) + xi)
            inside = !inside;
        }
        if (!inside) continue;
        occupancy[static_cast<std::size_t>(chart.index({cx, cy}))] = core::kOccupied;
        ++burnt;
      }
    }
    if (burnt == 0) {
      throw config::ConfigError(
          where, zone.key,
          "the polygon holds no cell centre of the chart " + chart_yaml + " (" + std::to_string(chart.width()) + " x " +
          std::to_string(chart.height()) + " cells): it is off the chart or thinner than a cell");
    }
  }
  if (std::none_of(occupancy.begin(), occupancy.end(), [](auto c) { return c == core::kFree; })) {
    throw config::ConfigError(where, "no_go_zones",
                              "the zones cover every water cell of the chart " + chart_yaml +
                                  ": no water is left to sail");
  }
  return core::Grid(chart.width(), chart.height(), chart.resolution(), std::move(occupancy),
                    chart.origin_x(), chart.origin_y());
}

}  // namespace usv::scenario
