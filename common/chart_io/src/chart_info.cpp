#include "usv/chart_io/chart_info.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "usv/config/config_node.hpp"
#include "usv/core/components.hpp"

namespace usv::chart_io {

namespace {

constexpr double kPi = 3.14159265358979323846;
// WGS 84.
constexpr double kSemiMajorM = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;

// Metres per degree of latitude and of longitude at latitude `lat_deg` on WGS 84.
double metres_per_degree_latitude(double lat_deg) {
  const double e2 = kFlattening * (2.0 - kFlattening);
  const double s = std::sin(lat_deg * kPi / 180.0);
  return kPi / 180.0 * kSemiMajorM * (1.0 - e2) / std::pow(1.0 - e2 * s * s, 1.5);
}
double metres_per_degree_longitude(double lat_deg) {
  const double e2 = kFlattening * (2.0 - kFlattening);
  const double phi = lat_deg * kPi / 180.0;
  const double s = std::sin(phi);
  return kPi / 180.0 * kSemiMajorM * std::cos(phi) / std::sqrt(1.0 - e2 * s * s);
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string latitude_text(double lat) { return fmt("%.6g", std::abs(lat)) + (lat < 0 ? "°S" : "°N"); }
// East past 180 (a chart across the antimeridian) is written as west: 180.5 is 179.5°W.
std::string longitude_text(double lon) {
  if (lon > 180.0) lon -= 360.0;
  return fmt("%.6g", std::abs(lon)) + (lon < 0 ? "°W" : "°E");
}

// A UTM grid's edges must be coordinates of its zone: within 2,000 km of the central meridian's
// 500,000 m easting (a grid of usv chart make reaches ~1,700 km at 30° of longitude), and on the
// zone's side of the pole (northings from the equator, or from the false 10,000,000 m of a
// southern zone, within 9,990 km). Beyond, the cells have no place on the earth: x_min: 1e12 was
// taken, and every picture then failed inside PROJ, naming nothing.
void check_utm_edges(const config::ConfigNode& block, const GeoBounds& g, double resolution_m) {
  constexpr double kCentralEasting = 500000.0, kMaxOffMeridian = 2.0e6, kMaxFromEquator = 9.99e6;
  const double x_max = g.x_min_m + g.width * resolution_m;
  if (!(std::abs(g.x_min_m - kCentralEasting) <= kMaxOffMeridian &&
        std::abs(x_max - kCentralEasting) <= kMaxOffMeridian)) {
    block.fail("x_min",
               "the grid's eastings " + fmt("%.0f", g.x_min_m) + " to " + fmt("%.0f", x_max) +
                   " m are not within 2,000 km of the zone's central meridian (easting 500000 m)");
  }
  const double equator = g.utm_north ? 0.0 : 1.0e7;
  const double y_max = g.y_min_m + g.height * resolution_m;
  if (!(std::abs(g.y_min_m - equator) <= kMaxFromEquator &&
        std::abs(y_max - equator) <= kMaxFromEquator)) {
    block.fail("y_min", "the grid's northings " + fmt("%.0f", g.y_min_m) + " to " +
                            fmt("%.0f", y_max) + " m pass a pole (UTM zone " +
                            std::to_string(g.utm_zone) + (g.utm_north ? "N" : "S") +
                            ": northings within 9,990 km of " + fmt("%.0f", equator) + " m)");
  }
}

}  // namespace

std::optional<GeoBounds> load_geo_bounds(const std::filesystem::path& yaml_path,
                                         int expected_width, int expected_height) {
  const auto doc = config::ConfigNode::load_file(yaml_path);
  const auto block = doc.optional_child("geo");
  if (!block) return std::nullopt;
  block->allow_only({"crs", "west", "east", "south", "north", "width", "height", "x_min", "y_min"});
  GeoBounds g;
  g.crs = block->required<std::string>("crs");
  const bool utm = g.crs.size() == 10 && (g.crs.rfind("EPSG:326", 0) == 0 || g.crs.rfind("EPSG:327", 0) == 0) &&
                   std::isdigit(static_cast<unsigned char>(g.crs[8])) && std::isdigit(static_cast<unsigned char>(g.crs[9]));
  if (utm) {
    g.utm_zone = std::stoi(g.crs.substr(8));
    g.utm_north = g.crs[7] == '6';
    if (g.utm_zone < 1 || g.utm_zone > 60) block->fail("crs", "no UTM zone " + std::to_string(g.utm_zone) + " (1 to 60)");
    g.x_min_m = block->required<double>("x_min");
    g.y_min_m = block->required<double>("y_min");
  } else if (g.crs != "EPSG:4326") {
    block->fail("crs", "expected EPSG:4326 (degrees on WGS 84) or a WGS 84 UTM zone EPSG:326zz / EPSG:327zz, got \"" +
                           g.crs + "\"");
  }
  if (!utm) {
    for (const char* key : {"x_min", "y_min"}) {
      if (block->has(key)) block->fail(key, "only a UTM grid has x_min and y_min (crs is " + g.crs + ")");
    }
  }
  g.west = block->required<double>("west");
  g.east = block->required<double>("east");
  g.south = block->required<double>("south");
  g.north = block->required<double>("north");
  g.width = block->required<int>("width");
  g.height = block->required<int>("height");
  for (const char* key : {"south", "north"}) {
    const double v = block->required<double>(key);
    if (!(v >= -90.0 && v <= 90.0)) block->fail(key, "a latitude must be in [-90, 90], got " + fmt("%g", v));
  }
  for (const char* key : {"west", "east"}) {
    const double v = block->required<double>(key);
    if (!(v >= -180.0 && v <= 360.0)) block->fail(key, "a longitude must be in [-180, 360], got " + fmt("%g", v));
  }
  if (!(g.east > g.west)) {
    block->fail("east", "must be east of west (" + fmt("%g", g.west) + "), got " + fmt("%g", g.east) +
                            "; a chart across the antimeridian takes east > 180");
  }
  if (g.east - g.west > 360.0) {
    block->fail("east", "a chart spans at most 360° of longitude, got " + fmt("%g", g.west) +
                            " to " + fmt("%g", g.east));
  }
  if (!(g.north > g.south)) {
    block->fail("north", "must be north of south (" + fmt("%g", g.south) + "), got " + fmt("%g", g.north));
  }
  if (g.width != expected_width || g.height != expected_height) {
    block->fail("width", "the geo block says " + std::to_string(g.width) + " x " + std::to_string(g.height) +
                             " cells but the image has " + std::to_string(expected_width) + " x " +
                             std::to_string(expected_height));
  }
  if (utm) check_utm_edges(*block, g, doc.optional<double>("resolution", 0.0));
  return g;
}

CellSizeOnEarth cell_size_on_earth(const GeoBounds& geo, double resolution_m) {
  CellSizeOnEarth c;
  if (geo.utm()) {
    // Grid cells are square; on the ground they are k times smaller, with the UTM scale
    // factor k ~ 0.9996 (1 + d^2 / 2R^2) at a distance d from the central meridian
    // (500 km easting), good to a few parts per million within a zone.
    const double r = 6371000.0;
    const auto ground = [&](double easting) {
      const double d = easting - 500000.0;
      return resolution_m / (0.9996 * (1.0 + d * d / (2.0 * r * r)));
    };
    const double x_max = geo.x_min_m + geo.width * resolution_m;
    const double x_mid = 0.5 * (geo.x_min_m + x_max);
    c.east_west_south_m = c.east_west_north_m = ground(std::abs(geo.x_min_m - 500000.0) > std::abs(x_max - 500000.0)
                                                           ? geo.x_min_m : x_max);
    c.east_west_centre_m = c.north_south_m = ground(x_mid);
    const bool straddles = geo.x_min_m <= 500000.0 && x_max >= 500000.0;
    for (double m : {c.east_west_south_m, c.east_west_centre_m, straddles ? ground(500000.0) : c.east_west_centre_m}) {
      c.worst_deviation = std::max(c.worst_deviation, std::abs(m / resolution_m - 1.0));
    }
    return c;
  }
  const double dlon = (geo.east - geo.west) / geo.width;
  const double dlat = (geo.north - geo.south) / geo.height;
  const double centre = 0.5 * (geo.south + geo.north);
  c.east_west_south_m = dlon * metres_per_degree_longitude(geo.south);
  c.east_west_centre_m = dlon * metres_per_degree_longitude(centre);
  c.east_west_north_m = dlon * metres_per_degree_longitude(geo.north);
  c.north_south_m = dlat * metres_per_degree_latitude(centre);
  for (double m : {c.east_west_south_m, c.east_west_centre_m, c.east_west_north_m, c.north_south_m}) {
    c.worst_deviation = std::max(c.worst_deviation, std::abs(m / resolution_m - 1.0));
  }
  return c;
}

namespace {
std::optional<std::string> warning_of(const std::filesystem::path& yaml_path,
                                      const std::optional<CellSizeOnEarth>& size,
                                      double resolution_m) {
  if (!size || size->worst_deviation <= kResolutionWarning) return std::nullopt;
  const auto& c = *size;
  const double lo = std::min(c.east_west_north_m, c.east_west_south_m);
  const double hi = std::max(c.east_west_north_m, c.east_west_south_m);
  char east_west[64];
  if (std::lround(lo) == std::lround(hi))
    std::snprintf(east_west, sizeof east_west, "%.0f", lo);
  else
    std::snprintf(east_west, sizeof east_west, "%.0f-%.0f", lo, hi);
  char text[512];
  std::snprintf(text, sizeof text,
                "%s: resolution %g m, but its geo block makes the cells %s m east-west "
                "and %.0f m north-south on earth (up to %.0f %% off): distances, the radar's "
                "range in cells and path lengths all follow resolution; is it right?",
                yaml_path.string().c_str(), resolution_m, east_west, c.north_south_m,
                100.0 * c.worst_deviation);
  return std::string(text);
}
}  // namespace

std::optional<std::string> resolution_warning(const std::filesystem::path& yaml_path, int width,
                                              int height, double resolution_m) {
  const auto geo = load_geo_bounds(yaml_path, width, height);
  if (!geo) return std::nullopt;
  return warning_of(yaml_path, cell_size_on_earth(*geo, resolution_m), resolution_m);
}

ChartInfo describe_chart(const std::filesystem::path& yaml_path) {
  const Chart chart = load_chart(yaml_path);
  ChartInfo info;
  info.name = chart.name;
  info.yaml_path = chart.metadata.yaml_path;
  info.image_path = chart.metadata.image_path;
  info.width = chart.grid.width();
  info.height = chart.grid.height();
  info.resolution_m = chart.grid.resolution();
  info.water_cells = chart.grid.water_cell_count();
  info.water_share = static_cast<double>(info.water_cells) / (static_cast<double>(info.width) * info.height);
  const core::WaterComponents areas(chart.grid, core::MotionRules{});
  for (int i = 0; i < areas.count(); ++i) info.water_areas.push_back(static_cast<long long>(areas.members(i).size()));
  std::sort(info.water_areas.begin(), info.water_areas.end(), std::greater<>());
  info.geo = load_geo_bounds(yaml_path, info.width, info.height);
  if (info.geo) info.cell_size = cell_size_on_earth(*info.geo, info.resolution_m);
  info.resolution_warning = warning_of(yaml_path, info.cell_size, info.resolution_m);
  return info;
}

std::string format_chart_info(const ChartInfo& info) {
  std::ostringstream out;
  const long long cells = static_cast<long long>(info.width) * info.height;
  out << "chart        " << info.name << " (" << info.yaml_path << ")\n";
  out << "image        " << info.image_path << "\n";
  out << "size         " << info.width << " x " << info.height << " cells, "
      << fmt("%g", info.resolution_m) << " m per cell: " << fmt("%.2f", info.width * info.resolution_m / 1000.0)
      << " x " << fmt("%.2f", info.height * info.resolution_m / 1000.0) << " km\n";
  out << "water        " << fmt("%.1f", 100.0 * info.water_share) << " % (" << info.water_cells << " of "
      << cells << " cells)\n";
  out << "water areas  " << info.water_areas.size()
      << " (connected under the motion rules: 8 neighbours, no corner cutting)";
  const std::size_t shown = std::min<std::size_t>(info.water_areas.size(), 8);
  if (shown > 0) {
    out << "; cells:";
    for (std::size_t i = 0; i < shown; ++i) out << (i ? ", " : " ") << info.water_areas[i];
    if (info.water_areas.size() > shown) out << ", ... (" << info.water_areas.size() - shown << " more)";
    out << "; largest " << fmt("%.1f", 100.0 * info.water_areas[0] / std::max(1LL, info.water_cells))
        << " % of the water";
  }
  out << "\n";
  if (!info.geo) {
    out << "geo          none (a grid in metres only; no geo block)\n";
    return out.str();
  }
  const auto& g = *info.geo;
  out << "bounds       " << latitude_text(g.south) << " to " << latitude_text(g.north) << ", "
      << longitude_text(g.west) << " to " << longitude_text(g.east) << " (" << g.crs << ")\n";
  const auto& c = *info.cell_size;
  if (g.utm()) {
    out << "grid         UTM zone " << g.utm_zone << (g.utm_north ? "N" : "S") << ", western edge at easting "
        << fmt("%.0f", g.x_min_m) << " m, southern edge at northing " << fmt("%.0f", g.y_min_m) << " m\n";
    out << "cell on earth " << fmt("%.2f", c.east_west_centre_m) << " m at the centre, "
        << fmt("%.2f", c.east_west_south_m) << " m at the edge furthest from the central meridian\n";
    out << "             up to " << fmt("%.3f", 100.0 * c.worst_deviation)
        << " % off the declared " << fmt("%g", info.resolution_m) << " m (UTM's scale factor)\n";
  } else {
    out << "cell on earth east-west " << fmt("%.1f", c.east_west_south_m) << " m (south edge), "
        << fmt("%.1f", c.east_west_centre_m) << " m (centre), " << fmt("%.1f", c.east_west_north_m)
        << " m (north edge); north-south " << fmt("%.1f", c.north_south_m) << " m\n";
    out << "             up to " << fmt("%.2f", 100.0 * c.worst_deviation) << " % off the declared "
        << fmt("%g", info.resolution_m) << " m (a degree grid's cells are not square metres)\n";
  }
  if (info.resolution_warning) out << "warning      " << *info.resolution_warning << "\n";
  return out.str();
}

nlohmann::json to_json(const ChartInfo& info) {
  nlohmann::json j = {{"name", info.name},
                      {"yaml", info.yaml_path},
                      {"image", info.image_path},
                      {"width", info.width},
                      {"height", info.height},
                      {"resolution_m", info.resolution_m},
                      {"water_cells", info.water_cells},
                      {"water_share", info.water_share},
                      {"water_areas", info.water_areas}};
  if (info.geo) {
    const auto& g = *info.geo;
    j["geo"] = {{"crs", g.crs}, {"west", g.west}, {"east", g.east}, {"south", g.south}, {"north", g.north}};
    if (g.utm()) {
      j["geo"]["utm_zone"] = std::to_string(g.utm_zone) + (g.utm_north ? "N" : "S");
      j["geo"]["x_min"] = g.x_min_m;
      j["geo"]["y_min"] = g.y_min_m;
    }
    const auto& c = *info.cell_size;
    j["cell_size_on_earth_m"] = {{"east_west_south", c.east_west_south_m},
                                 {"east_west_centre", c.east_west_centre_m},
                                 {"east_west_north", c.east_west_north_m},
                                 {"north_south", c.north_south_m},
                                 {"worst_deviation", c.worst_deviation}};
  }
  if (info.resolution_warning) j["resolution_warning"] = *info.resolution_warning;
  return j;
}

}  // namespace usv::chart_io
