#include "usv/chart_make/gshhg_chart.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "shoreline_tiles.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/process/child.hpp"

namespace usv::chart_make {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerDegreeLatitude = 111320.0;  // within 0.6 % anywhere; sizes the fine mask only
constexpr int kOversampling = 4;                       // fine mask pixels per cell side
constexpr long long kMaxFinePixels = 300'000'000;      // ~300 MB of mask

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string region_text(const Region& r) {
  return num(r.west) + "/" + num(r.east) + "/" + num(r.south) + "/" + num(r.north);
}

// Points along the boundary of a box, `n` per edge, for projecting its extent.
void box_boundary(double x0, double x1, double y0, double y1, int n, std::vector<double>& xs,
                  std::vector<double>& ys) {
  xs.clear();
  ys.clear();
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    for (const auto& [x, y] : {std::pair{x0 + t * (x1 - x0), y0}, std::pair{x0 + t * (x1 - x0), y1},
                               std::pair{x0, y0 + t * (y1 - y0)}, std::pair{x1, y0 + t * (y1 - y0)}}) {
      xs.push_back(x);
      ys.push_back(y);
    }
  }
}

struct TempDir {
  TempDir() {
    // The error_code overload: a TMPDIR that is no folder (or a name the file system refuses)
    // would otherwise escape as filesystem_error, not saying where the folder was to be made.
    std::error_code ec;
    const auto tmp = std::filesystem::temp_directory_path(ec);
    if (ec) {
      const char* env = std::getenv("TMPDIR");
      throw ChartMakeError("no folder for GMT's temporary files: TMPDIR=" + std::string(env ? env : "") + ": " +
                           ec.message());
    }
    std::string tmpl = (tmp / "usv_chart_make_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw ChartMakeError("cannot create a temporary folder in " + tmpl);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path path;
};

// The region's central longitude in [-180, 180), also for a region whose east passes 180.
double centre_longitude(const Region& r) {
  const double c = 0.5 * (r.west + r.east);
  return c >= 180 ? c - 360 : c;
}

// PROJ gives longitudes in [-180, 180]; near the antimeridian a grid's points then jump
// from 180 to -180. Each is taken within 180° of the region's centre, so that a region
// across the antimeridian stays one interval (east past 180), the form GMT's -R takes.
void unwrap_longitudes(std::vector<double>& lons, double centre) {
  for (double& lon : lons) lon = centre + std::remainder(lon - centre, 360.0);
}

}  // namespace

void normalise_longitude_span(double& west, double& east) {
  if (west >= 180) west -= 360, east -= 360;
  if (west > east && east + 360 - west <= 180) east += 360;  // across the antimeridian
}

Region parse_region(const std::string& text) {
  Region r;
  double* fields[] = {&r.west, &r.east, &r.south, &r.north};
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  if (parts.size() != 4 || (!text.empty() && text.back() == '/')) {
    throw ChartMakeError("--region \"" + text + "\": expected four numbers W/E/S/N in degrees, west and south negative");
  }
  for (int n = 0; n < 4; ++n) {
    const std::string& part = parts[static_cast<std::size_t>(n)];
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) {
      throw ChartMakeError("--region \"" + text + "\": \"" + part + "\" is not a number of degrees (expected W/E/S/N)");
    }
    *fields[n] = v;
  }
  // Longitudes as GMT takes them: -180..180, or 0..360 for the Pacific. A region across
  // the antimeridian is written either way, 179.5/-179.5 or 179.5/180.5; it is kept as
  // west in [-180, 180) and east = west + its width, so east may pass 180 (the chart YAML's
  // geo block takes that form too).
  for (const double v : {r.west, r.east}) {
    if (!(v >= -180 && v <= 360)) {
      throw ChartMakeError("--region " + text + ": longitude " + num(v) + " is outside [-180, 360] (expected W/E/S/N, "
                           "west and south negative, or 0-360 east)");
    }
  }
  normalise_longitude_span(r.west, r.east);
  if (r.west >= r.east) {
    throw ChartMakeError("--region " + text + ": west (" + num(r.west) + ") must be less than east (" + num(r.east) +
                         "); a region across the antimeridian is written 179.5/-179.5 or 179.5/180.5");
  }
  if (r.south >= r.north) {
    throw ChartMakeError("--region " + text + ": south (" + num(r.south) + ") must be less than north (" + num(r.north) + ")");
  }
  if (r.south < -80 || r.north > 84) {
    throw ChartMakeError("--region " + text + ": UTM covers 80°S to 84°N; a region nearer a pole needs a polar "
                         "stereographic grid, which is not supported");
  }
  return r;
}

UtmGrid plan_utm_grid(const Region& region, double cell_m, int max_cells_per_side) {
  if (!(cell_m > 0) || !std::isfinite(cell_m)) throw ChartMakeError("--cell " + num(cell_m) + ": must be a positive number of metres");
  // Transverse Mercator stretches with the distance from its central meridian: 15° off it at
  // the equator a cell of the grid covers 3.5 % less ground than its nominal size, and
  // towards 90° off it the projection runs to infinity (a box of all longitudes made a chart
  // 2,300 km wide, and PROJ failed on one of 358°).
  if (region.east - region.west > kMaxLongitudeSpan) {
    throw ChartMakeError("the region " + region_text(region) + " spans " +
                         num(region.east - region.west) +
                         "° of longitude; one UTM grid holds at most " + num(kMaxLongitudeSpan) +
                         "° (15° each side of its central meridian): make several charts");
  }
  const double lon_c = centre_longitude(region);
  const double lat_c = 0.5 * (region.south + region.north);
  UtmGrid g;
  g.zone = std::clamp(static_cast<int>(std::floor((lon_c + 180.0) / 6.0)) + 1, 1, 60);
  g.north = lat_c >= 0;
  g.epsg = (g.north ? 32600 : 32700) + g.zone;
  g.cell_m = cell_m;
  const geo::UtmProjection utm(g.epsg);
  std::vector<double> xs, ys;
  box_boundary(region.west, region.east, region.south, region.north, 64, xs, ys);
  utm.to_utm(xs, ys);
  const auto [xmin, xmax] = std::minmax_element(xs.begin(), xs.end());
  const auto [ymin, ymax] = std::minmax_element(ys.begin(), ys.end());
  g.x_min_m = std::floor(*xmin / cell_m) * cell_m;
  g.y_min_m = std::floor(*ymin / cell_m) * cell_m;
  const double w = std::ceil((*xmax - g.x_min_m) / cell_m);
  const double h = std::ceil((*ymax - g.y_min_m) / cell_m);
  if (w < 2 || h < 2 || w > max_cells_per_side || h > max_cells_per_side) {
    throw ChartMakeError("--cell " + num(cell_m) + " over --region " + region_text(region) + " gives " + num(w) + " x " +
                         num(h) + " cells; a chart must have 2 to " + std::to_string(max_cells_per_side) +
                         " cells a side (choose a " + (w < 2 || h < 2 ? "smaller" : "larger") + " cell)");
  }
  // --max-cells bounds a side; the whole grid must also be a chart that load_chart reads
  // (with --max-cells 2000000000 a 1 mm cell asked GDAL for 10^12 cells, and it crashed).
  if (w * h > static_cast<double>(chart_io::kMaxChartCells)) {
    throw ChartMakeError("--cell " + num(cell_m) + " over --region " + region_text(region) +
                         " gives " + num(w) + " x " + num(h) + " cells; a chart may have at most " +
                         std::to_string(chart_io::kMaxChartCells) +
                         " cells (8192 x 8192; choose a larger cell)");
  }
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  return g;
}

double LandMask::land_share() const {
  if (land.empty()) return 0.0;
  return static_cast<double>(std::count(land.begin(), land.end(), 1)) / static_cast<double>(land.size());
}

LandMask make_land_mask(const Region& region, const UtmGrid& grid, const MaskOptions& options) {
  const auto gmt = process::find_on_path("gmt");
  if (gmt.empty()) throw ChartMakeError("gmt not found on PATH (apt-get install gmt gmt-gshhg-full)");
  const geo::UtmProjection utm(grid.epsg);
  // The lat/lon box that holds the whole UTM grid, one fine pixel wider each side.
  std::vector<double> xs, ys;
  box_boundary(grid.x_min_m, grid.x_min_m + grid.width * grid.cell_m, grid.y_min_m,
               grid.y_min_m + grid.height * grid.cell_m, 64, xs, ys);
  utm.to_lon_lat(xs, ys);
  const double lon_c = 0.5 * (region.west + region.east);  // east of 180 for a region across it
  unwrap_longitudes(xs, lon_c);
  double west = *std::min_element(xs.begin(), xs.end()), east = *std::max_element(xs.begin(), xs.end());
  double south = *std::min_element(ys.begin(), ys.end()), north = *std::max_element(ys.begin(), ys.end());
  const double dlat = grid.cell_m / kOversampling / kMetresPerDegreeLatitude;
  const double widest_lat = (south <= 0 && north >= 0) ? 0.0 : std::min(std::abs(south), std::abs(north));
  const double dlon = dlat / std::cos(widest_lat * kPi / 180.0);
  west -= dlon, east += dlon, south -= dlat, north += dlat;
  // GMT is given the box and the pixel size to 10 digits, and fits a whole number of pixels
  // into the box (the same pixels as when it was one run); the grid is what it then rasterises.
  detail::FineGrid fine_grid;
  fine_grid.west = std::strtod(num(west).c_str(), nullptr);
  fine_grid.east = std::strtod(num(east).c_str(), nullptr);
  fine_grid.south = std::strtod(num(south).c_str(), nullptr);
  fine_grid.north = std::strtod(num(north).c_str(), nullptr);
  const double fine_pixels = (east - west) / dlon * ((north - south) / dlat);
  if (fine_pixels > kMaxFinePixels) {
    throw ChartMakeError("the shoreline mask for this grid would have " + num(fine_pixels) + " pixels (limit " +
                         num(kMaxFinePixels) + "): choose a larger --cell or a smaller --region");
  }
  fine_grid.columns =
      std::llround((fine_grid.east - fine_grid.west) / std::strtod(num(dlon).c_str(), nullptr));
  fine_grid.rows =
      std::llround((fine_grid.north - fine_grid.south) / std::strtod(num(dlat).c_str(), nullptr));

  TempDir tmp;
  const std::vector<std::uint8_t> fine =
      detail::rasterise_shoreline(gmt, fine_grid, options, tmp.path);
  const long long fw = fine_grid.columns, fh = fine_grid.rows;
  const double fine_dlon = fine_grid.dlon(), fine_dlat = fine_grid.dlat();

  LandMask mask;
  mask.grid = grid;
  mask.region = region;
  mask.land.assign(static_cast<std::size_t>(grid.width) * grid.height, 0);
  std::vector<double> cx, cy;
  for (int row = 0; row < grid.height; ++row) {
    cx.clear();
    cy.clear();
    const double y = grid.y_min_m + (grid.height - row - 0.5) * grid.cell_m;  // row 0 is the north
    for (int col = 0; col < grid.width; ++col) {
      cx.push_back(grid.x_min_m + (col + 0.5) * grid.cell_m);
      cy.push_back(y);
    }
    utm.to_lon_lat(cx, cy);
    unwrap_longitudes(cx, lon_c);
    for (int col = 0; col < grid.width; ++col) {
      const long long fx =
          static_cast<long long>(std::floor((cx[col] - fine_grid.west) / fine_dlon));
      const long long fy =
          static_cast<long long>(std::floor((cy[col] - fine_grid.north) / -fine_dlat));
      if (fx < 0 || fy < 0 || fx >= fw || fy >= fh) throw ChartMakeError("a cell centre fell outside the shoreline mask");
      mask.land[static_cast<std::size_t>(row) * grid.width + col] =
          fine[static_cast<std::size_t>(fy * fw + fx)] ? 1 : 0;
    }
  }
  return mask;
}

void write_chart(const LandMask& mask, const std::filesystem::path& yaml_path, const std::string& command_line,
                 const std::string& source) {
  const auto& g = mask.grid;
  if (yaml_path.extension() != ".yaml") throw ChartMakeError("-o " + yaml_path.string() + ": expected NAME.yaml");
  const auto dir = yaml_path.has_parent_path() ? yaml_path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto png_path = dir / (yaml_path.stem().string() + ".png");
  cv::Mat img(g.height, g.width, CV_8UC1);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) img.at<std::uint8_t>(r, c) = mask.land[static_cast<std::size_t>(r) * g.width + c] ? 0 : 255;
  }
  if (!cv::imwrite(png_path.string(), img)) throw ChartMakeError("cannot write " + png_path.string());
  std::ofstream out(yaml_path);
  out << "# " << source << " on a UTM grid, made by\n"
      << "#   " << command_line << "\n"
      << "image: " << png_path.filename().string() << "\n"
      << "resolution: " << num(g.cell_m) << "        # metres per cell, square on the UTM grid\n"
      << "origin: [0.0, 0.0, 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
      << "geo:\n"
      << "  crs: EPSG:" << g.epsg << "   # WGS 84 / UTM zone " << g.zone << (g.north ? "N" : "S") << "\n"
      << "  x_min: " << num(g.x_min_m) << "   # easting of the western edge, m\n"
      << "  y_min: " << num(g.y_min_m) << "   # northing of the southern edge, m\n"
      << "  width: " << g.width << "\n  height: " << g.height << "\n"
      << "  west: " << num(mask.region.west) << "    # the region asked for, degrees\n"
      << "  east: " << num(mask.region.east) << "\n"
      << "  south: " << num(mask.region.south) << "\n"
      << "  north: " << num(mask.region.north) << "\n";
  if (!out.flush()) throw ChartMakeError("cannot write " + yaml_path.string());
}

}  // namespace usv::chart_make
