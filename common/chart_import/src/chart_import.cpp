#include "usv/chart_import/chart_import.hpp"

#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <vector>

namespace usv::chart_import {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerDegreeLatitude = 111320.0;  // sizes a default cell only
constexpr int kDefaultCellsOnLongerSide = 500;
constexpr long long kMaxRasterWindowPixels = 64'000'000;  // ~256 MB of float pixels read at once

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string box_text(const chart_make::Region& r) {
  return num(r.west) + "," + num(r.south) + "," + num(r.east) + "," + num(r.north);
}

[[noreturn]] void fail(const ImportOptions& o, const std::string& what) {
  throw ChartImportError(o.source.string() + ": " + what);
}

// GDAL reports through CPLError; while we open and read we keep its messages for our own
// errors instead of letting it print them.
struct QuietGdal {
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  static std::string last() {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? std::string(" (GDAL: ") + m + ")" : std::string();
  }
};

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* t) const {
    OGRCoordinateTransformation::DestroyCT(t);
  }
};
using Transform = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

OGRSpatialReference srs_of_epsg(int epsg) {
  OGRSpatialReference s;
  s.importFromEPSG(epsg);
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

Transform make_transform(const OGRSpatialReference& from, const OGRSpatialReference& to,
                         const ImportOptions& o) {
  Transform t(OGRCreateCoordinateTransformation(&from, &to));
  if (!t)
    fail(o, "PROJ cannot transform its coordinate reference system to the chart's" +
                QuietGdal::last());
  return t;
}

// The lon/lat box of a box given in the source's coordinates (its boundary projected,
// so a projected source's curved edges are inside).
chart_make::Region lon_lat_box(OGRCoordinateTransformation& to_wgs84, const OGREnvelope& e) {
  std::vector<double> xs, ys;
  constexpr int n = 32;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double x = e.MinX + t * (e.MaxX - e.MinX), y = e.MinY + t * (e.MaxY - e.MinY);
    xs.insert(xs.end(), {x, x, e.MinX, e.MaxX});
    ys.insert(ys.end(), {e.MinY, e.MaxY, y, y});
  }
  std::vector<int> ok(xs.size());
  to_wgs84.Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
  chart_make::Region r{1e9, -1e9, 1e9, -1e9};
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!ok[i]) continue;
    r.west = std::min(r.west, xs[i]);
    r.east = std::max(r.east, xs[i]);
    r.south = std::min(r.south, ys[i]);
    r.north = std::max(r.north, ys[i]);
  }
  return r;
}

// The region the chart covers: the box asked for (which must overlap the data) or the
// data's own extent (which must fit one UTM grid).
chart_make::Region choose_region(const ImportOptions& o, const chart_make::Region& data) {
  if (!(data.west <= data.east && data.south <= data.north))
    fail(o, "the data has no extent in latitude/longitude");
  if (o.bbox) {
    const auto& b = *o.bbox;
    // A box across the antimeridian (east past 180) overlaps data at -180..-179 too, and
    // data in 0-360 longitudes a box west of 180: compared as they are and a turn either way.
    const auto overlaps_in_longitude = [&](double shift) {
      return b.west < data.east + shift && b.east > data.west + shift;
    };
    if (!(overlaps_in_longitude(0) || overlaps_in_longitude(360) || overlaps_in_longitude(-360)) ||
        b.south >= data.north || b.north <= data.south) {
      fail(o, "--bbox " + box_text(b) + " lies outside the data, which spans " + box_text(data) +
                  " (W,S,E,N)");
    }
    return b;
  }
  // Data in 0-360 longitudes (as rasters of the Pacific often are) is the same place at
  // -180..180, and data in that form just across 180 is a region across the antimeridian,
  // kept with east past 180 as usv chart make keeps one. Data written at -180..180 on both
  // sides of the antimeridian spans the whole circle here, and needs the --bbox.
  chart_make::Region region = data;
  chart_make::normalise_longitude_span(region.west, region.east);
  if (region.west < -180 || region.east > 360 || region.east - region.west > 180) {
    fail(o, "the data spans longitudes " + num(data.west) + " to " + num(data.east) +
                ", across the antimeridian or too wide for one UTM grid: give a --bbox (across the "
                "antimeridian: 179.5,S,-179.5,N)");
  }
  if (region.south < -80 || region.north > 84) {
    fail(o, "the data reaches latitude " + num(region.south < -80 ? region.south : region.north) +
                "; UTM covers 80°S to 84°N: give a --bbox away from the pole");
  }
  if (region.west == region.east || region.south == region.north)
    fail(o, "the data's extent is a line or a point");
  return region;
}

chart_make::UtmGrid plan_grid(const ImportOptions& o, const chart_make::Region& region,
                              double default_cell) {
  const double cell = o.cell_m.value_or(default_cell);
  try {
    return chart_make::plan_utm_grid(region, cell, o.max_cells_per_side);
  } catch (const chart_make::ChartMakeError& e) {
    fail(o, std::string("box ") + box_text(region) + " (W,S,E,N): " + e.what());
  }
}

double default_vector_cell(const chart_make::Region& r) {
  const double lat_c = 0.5 * (r.south + r.north);
  const double w = (r.east - r.west) * kMetresPerDegreeLatitude * std::cos(lat_c * kPi / 180.0);
  const double h = (r.north - r.south) * kMetresPerDegreeLatitude;
  return std::max(1.0, std::round(std::max(w, h) / kDefaultCellsOnLongerSide));
}

// The grid as an in-memory raster in UTM, for GDAL's rasteriser; band 1 is the
// obstacle mask, band 2 marks cells inside the coverage.
Dataset grid_raster(const chart_make::UtmGrid& g) {
  auto* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  Dataset ds(mem->Create("", g.width, g.height, 2, GDT_Byte, nullptr));
  if (!ds) {
    throw ChartImportError("GDAL could not make a " + std::to_string(g.width) + " x " +
                           std::to_string(g.height) + " raster in memory" + QuietGdal::last());
  }
  double gt[6] = {g.x_min_m, g.cell_m, 0.0, g.y_min_m + g.height * g.cell_m, 0.0, -g.cell_m};
  ds->SetGeoTransform(gt);
  const auto utm = srs_of_epsg(g.epsg);
  ds->SetSpatialRef(&utm);
  return ds;
}

// Burns `value` into `band` under every geometry (already in UTM). `all_touched`: every
// cell the geometry touches (hazards), else cells whose centre it holds (land, depth).
void burn(GDALDataset& ds, int band, std::vector<std::unique_ptr<OGRGeometry>>& geoms, double value,
          bool all_touched) {
  if (geoms.empty()) return;
  std::vector<OGRGeometryH> handles;
  for (auto& g : geoms) handles.push_back(OGRGeometry::ToHandle(g.get()));
  std::vector<double> values(handles.size(), value);
  char** options = all_touched ? CSLSetNameValue(nullptr, "ALL_TOUCHED", "TRUE") : nullptr;
  int bands[] = {band};
  const CPLErr err = GDALRasterizeGeometries(
      GDALDataset::ToHandle(&ds), 1, bands, static_cast<int>(handles.size()), handles.data(),
      nullptr, nullptr, values.data(), options, nullptr, nullptr);
  CSLDestroy(options);
  if (err != CE_None) throw ChartImportError("GDAL failed to rasterise" + QuietGdal::last());
}

bool polygonal(const OGRGeometry& g) {
  const auto t = wkbFlatten(g.getGeometryType());
  return OGR_GT_IsSubClassOf(t, wkbCurvePolygon) || OGR_GT_IsSubClassOf(t, wkbMultiSurface);
}

// A feature's geometry in UTM, or null if it has none or PROJ cannot move it.
std::unique_ptr<OGRGeometry> to_utm(const OGRFeature& f, OGRCoordinateTransformation& ct) {
  const OGRGeometry* g = f.GetGeometryRef();
  if (!g || g->IsEmpty()) return nullptr;
  std::unique_ptr<OGRGeometry> out(g->hasCurveGeometry() ? g->getLinearGeometry() : g->clone());
  if (out->transform(&ct) != OGRERR_NONE) return nullptr;
  return out;
}

chart_make::LandMask mask_of(GDALDataset& ds, const chart_make::UtmGrid& g,
                             const chart_make::Region& region, bool use_coverage) {
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  std::vector<std::uint8_t> obstacle(n), covered(n);
  if (ds.GetRasterBand(1)->RasterIO(GF_Read, 0, 0, g.width, g.height, obstacle.data(), g.width,
                                    g.height, GDT_Byte, 0, 0) != CE_None ||
      ds.GetRasterBand(2)->RasterIO(GF_Read, 0, 0, g.width, g.height, covered.data(), g.width,
                                    g.height, GDT_Byte, 0, 0) != CE_None) {
    throw ChartImportError("GDAL failed to read the rasterised grid" + QuietGdal::last());
  }
  chart_make::LandMask mask;
  mask.grid = g;
  mask.region = region;
  mask.land.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    mask.land[i] = (obstacle[i] || (use_coverage && !covered[i])) ? 1 : 0;
  return mask;
}

// ---- rasters ---------------------------------------------------------------------------

// A netCDF grid with CF longitude/latitude axes but no grid_mapping (what GMT writes, e.g.
// grdlandmask's masks) has no CRS in GDAL; its axes say it is lon/lat, taken as WGS 84.
bool cf_lon_lat(GDALDataset& src) {
  bool east = false, north = false;
  for (char** md = src.GetMetadata(); md && *md; ++md) {
    const std::string item = *md;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq < 6 || item.compare(eq - 6, 6, "#units") != 0) continue;
    const std::string value = item.substr(eq + 1);
    east = east || value == "degrees_east";
    north = north || value == "degrees_north";
  }
  return east && north;
}

chart_make::LandMask import_raster(const ImportOptions& o, GDALDataset& src,
                                   ImportSummary& summary) {
  summary.kind = SourceKind::kRaster;
  if (!o.layer.empty())
    fail(o, "--layer " + o.layer + ": a raster has no layers (--layer is for vector sources)");
  if (o.draft_m) fail(o, "--draft needs depth areas and soundings: an S-57 cell, not a raster");
  double gt[6];
  if (src.GetGeoTransform(gt) != CE_None)
    fail(o, "the raster has no geotransform, so its pixels are nowhere");
  const OGRSpatialReference* srs = src.GetSpatialRef();
  if (!srs && !cf_lon_lat(src)) fail(o, "the raster has no coordinate reference system");
  OGRSpatialReference src_srs(srs ? *srs : srs_of_epsg(4326));
  src_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const auto wgs84 = srs_of_epsg(4326);
  const int sw = src.GetRasterXSize(), sh = src.GetRasterYSize();
  OGREnvelope extent;
  for (const auto& [px, py] :
       {std::pair{0, 0}, std::pair{sw, 0}, std::pair{0, sh}, std::pair{sw, sh}}) {
    extent.Merge(gt[0] + px * gt[1] + py * gt[2], gt[3] + px * gt[4] + py * gt[5]);
  }
  const auto data = lon_lat_box(*make_transform(src_srs, wgs84, o), extent);
  const auto region = choose_region(o, data);
  // Default cell: the source pixel, in metres at the centre of the region.
  double pixel_m = 0.0;
  if (src_srs.IsGeographic()) {
    const double lat_c = 0.5 * (region.south + region.north);
    pixel_m = std::min(std::hypot(gt[1], gt[4]) * std::cos(lat_c * kPi / 180.0),
                       std::hypot(gt[2], gt[5])) *
              kMetresPerDegreeLatitude;
  } else {
    pixel_m =
        std::min(std::hypot(gt[1], gt[4]), std::hypot(gt[2], gt[5])) * src_srs.GetLinearUnits();
  }
  const auto grid = plan_grid(o, region, std::max(1.0, std::round(pixel_m)));

  // Each cell takes the pixel under its centre (as usv chart make does).
  const auto utm = srs_of_epsg(grid.epsg);
  const auto to_src = make_transform(utm, src_srs, o);
  double inv[6];
  if (!GDALInvGeoTransform(gt, inv)) fail(o, "the raster's geotransform cannot be inverted");
  const std::size_t n = static_cast<std::size_t>(grid.width) * grid.height;
  std::vector<double> cx(n), cy(n);
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      cx[row * static_cast<std::size_t>(grid.width) + col] =
          grid.x_min_m + (col + 0.5) * grid.cell_m;
      cy[row * static_cast<std::size_t>(grid.width) + col] =
          grid.y_min_m + (grid.height - row - 0.5) * grid.cell_m;
    }
  }
  std::vector<int> ok(n);
  to_src->Transform(static_cast<int>(n), cx.data(), cy.data(), nullptr, ok.data());
  // PROJ gives longitudes in -180..180; a geographic raster in 0-360 longitudes, or a
  // cell east of 180 on a raster across it, holds the cell a full turn away.
  const bool geographic = src_srs.IsGeographic();
  const double turn = geographic ? 2 * kPi / src_srs.GetAngularUnits() : 0.0;
  // The pixel (fx, fy) under source coordinates (x, y), if it is on the raster.
  const auto on_raster = [&](double x, double y, double& fx, double& fy) {
    fx = inv[0] + x * inv[1] + y * inv[2];
    fy = inv[3] + x * inv[4] + y * inv[5];
    return fx >= 0 && fy >= 0 && fx < sw && fy < sh;
  };
  std::vector<long long> pixel(n, -1);  // py * sw + px, or -1 off the raster
  int x0 = sw, y0 = sh, x1 = -1, y1 = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) continue;
    double fx = 0, fy = 0;
    if (!on_raster(cx[i], cy[i], fx, fy) &&
        !(geographic && (on_raster(cx[i] + turn, cy[i], fx, fy) ||
                         on_raster(cx[i] - turn, cy[i], fx, fy)))) {
      continue;
    }
    const int px = static_cast<int>(fx), py = static_cast<int>(fy);
    pixel[i] = static_cast<long long>(py) * sw + px;
    x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
  }
  chart_make::LandMask mask;
  mask.grid = grid;
  mask.region = region;
  mask.land.assign(n, 1);
  if (x1 < 0) return mask;
  const long long ww = x1 - x0 + 1, wh = y1 - y0 + 1;
  if (ww * wh > kMaxRasterWindowPixels) {
    fail(o, "the chart would read " + num(static_cast<double>(ww * wh)) +
                " pixels of the raster (limit " + num(kMaxRasterWindowPixels) +
                "): give a smaller --bbox");
  }
  std::vector<double> window(static_cast<std::size_t>(ww * wh));
  auto* band = src.GetRasterBand(1);
  if (band->RasterIO(GF_Read, x0, y0, static_cast<int>(ww), static_cast<int>(wh), window.data(),
                     static_cast<int>(ww), static_cast<int>(wh), GDT_Float64, 0, 0) != CE_None) {
    fail(o, "GDAL cannot read band 1" + QuietGdal::last());
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  for (std::size_t i = 0; i < n; ++i) {
    if (pixel[i] < 0) continue;  // off the raster: unknown, an obstacle
    const long long px = pixel[i] % sw - x0, py = pixel[i] / sw - y0;
    const double v = window[static_cast<std::size_t>(py * ww + px)];
    if (std::isnan(v) || (has_nodata && v == nodata)) continue;
    mask.land[i] = v > o.raster_threshold ? 1 : 0;
  }
  return mask;
}

// ---- vectors ---------------------------------------------------------------------------

std::vector<OGRLayer*> layers_with_geometry(GDALDataset& src) {
  std::vector<OGRLayer*> out;
  for (auto* layer : src.GetLayers()) {
    if (layer->GetGeomType() != wkbNone) out.push_back(layer);
  }
  return out;
}

std::string layer_names(GDALDataset& src) {
  std::string names;
  for (auto* layer : src.GetLayers())
    names += (names.empty() ? "" : ", ") + std::string(layer->GetName());
  return names.empty() ? "none" : names;
}

OGRSpatialReference layer_srs(OGRLayer& layer, const ImportOptions& o, bool assume_wgs84) {
  const OGRSpatialReference* s = layer.GetSpatialRef();
  if (!s && !assume_wgs84)
    fail(o, "layer " + std::string(layer.GetName()) + " has no coordinate reference system");
  OGRSpatialReference out = s ? *s : srs_of_epsg(4326);
  out.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return out;
}

chart_make::Region data_extent(const std::vector<OGRLayer*>& layers, const ImportOptions& o,
                               bool assume_wgs84) {
  const auto wgs84 = srs_of_epsg(4326);
  chart_make::Region all{1e9, -1e9, 1e9, -1e9};
  for (auto* layer : layers) {
    OGREnvelope e;
    if (layer->GetFeatureCount() == 0 || layer->GetExtent(&e, TRUE) != OGRERR_NONE) continue;
    const auto r = lon_lat_box(*make_transform(layer_srs(*layer, o, assume_wgs84), wgs84, o), e);
    all.west = std::min(all.west, r.west), all.east = std::max(all.east, r.east);
    all.south = std::min(all.south, r.south), all.north = std::max(all.north, r.north);
  }
  return all;
}

chart_make::LandMask import_vector(const ImportOptions& o, GDALDataset& src,
                                   ImportSummary& summary) {
  summary.kind = SourceKind::kVector;
  if (o.draft_m)
    fail(o, "--draft needs depth areas and soundings: an S-57 cell, not a plain vector file");
  std::vector<OGRLayer*> layers;
  if (!o.layer.empty()) {
    auto* layer = src.GetLayerByName(o.layer.c_str());
    if (!layer) fail(o, "no layer named \"" + o.layer + "\" (layers: " + layer_names(src) + ")");
    layers.push_back(layer);
  } else {
    layers = layers_with_geometry(src);
    if (layers.empty()) fail(o, "no layer with geometry (layers: " + layer_names(src) + ")");
  }
  // The chart covers the whole file, also when one layer is land: its other layers (the
  // water, buoys, limits) say how far the chart reaches.
  const auto region = choose_region(o, data_extent(layers_with_geometry(src), o, false));
  const auto grid = plan_grid(o, region, default_vector_cell(region));
  auto ds = grid_raster(grid);
  const auto utm = srs_of_epsg(grid.epsg);
  for (auto* layer : layers) {
    const auto ct = make_transform(layer_srs(*layer, o, false), utm, o);
    std::vector<std::unique_ptr<OGRGeometry>> land;
    layer->ResetReading();
    for (auto& f : *layer) {
      const OGRGeometry* g = f->GetGeometryRef();
      if (!g || !polygonal(*g)) continue;
      if (auto u = to_utm(*f, *ct)) land.push_back(std::move(u));
    }
    summary.land_features += static_cast<int>(land.size());
    burn(*ds, 1, land, 1, false);
  }
  if (summary.land_features == 0) {
    fail(o, (o.layer.empty() ? std::string("no layer has") : "layer " + o.layer + " has no") +
                " polygons; land must be areas (points and lines are not read)");
  }
  return mask_of(*ds, grid, region, false);
}

// ---- S-57 ------------------------------------------------------------------------------

struct S57Class {
  OGRLayer* layer = nullptr;
  std::string name;
};

double field_or_nan(const OGRFeature& f, const char* name) {
  const int i = f.GetFieldIndex(name);
  if (i < 0 || !f.IsFieldSetAndNotNull(i)) return std::nan("");
  return f.GetFieldAsDouble(i);
}

chart_make::LandMask import_s57(const ImportOptions& o, GDALDataset& src, ImportSummary& summary) {
  summary.kind = SourceKind::kS57;
  if (!o.layer.empty()) {
    fail(o, "--layer " + o.layer +
                ": an S-57 cell is read by its object classes (LNDARE, DEPARE, ...), not a layer");
  }
  const std::string stem = (o.source.parent_path() / o.source.stem()).string();
  for (int k = 1; k < 1000; ++k) {
    char ext[8];
    std::snprintf(ext, sizeof ext, ".%03d", k);
    // An update is NAME.001 beside NAME.000 (GDAL opens no other base), as long a name in the
    // folder just looked up; the error_code overload keeps a folder changed since then from
    // escaping as filesystem_error: there are no more updates.
    std::error_code ec;
    if (!std::filesystem::exists(stem + ext, ec)) break;
    ++summary.updates_applied;
  }
  auto* land = src.GetLayerByName("LNDARE");
  std::vector<OGRLayer*> depth;
  for (const char* name : {"DEPARE", "DRGARE"}) {
    if (auto* l = src.GetLayerByName(name)) depth.push_back(l);
  }
  const bool has_land = land && land->GetFeatureCount() > 0;
  const bool has_depth =
      std::any_of(depth.begin(), depth.end(), [](OGRLayer* l) { return l->GetFeatureCount() > 0; });
  if (!has_land && !has_depth) {
    fail(o,
         "an S-57 cell without land (LNDARE) or depth areas (DEPARE, DRGARE): nothing to tell "
         "water from land "
         "(layers: " +
             layer_names(src) + ")");
  }
  const auto region = choose_region(o, data_extent(layers_with_geometry(src), o, true));
  const auto grid = plan_grid(o, region, default_vector_cell(region));
  auto ds = grid_raster(grid);
  const auto utm = srs_of_epsg(grid.epsg);
  const auto ct = make_transform(srs_of_epsg(4326), utm, o);
  const double limit = o.draft_m ? *o.draft_m + o.safety_depth_m : 0.0;

  // Collects the features of one class that `keep` selects, in UTM.
  auto collect = [&](const char* name, auto keep, int* read, int* kept) {
    std::vector<std::unique_ptr<OGRGeometry>> out;
    auto* layer = src.GetLayerByName(name);
    if (!layer) return out;
    layer->ResetReading();
    for (auto& f : *layer) {
      if (read) ++*read;
      if (!keep(*f)) continue;
      if (auto u = to_utm(*f, *ct)) out.push_back(std::move(u));
    }
    if (kept) *kept += static_cast<int>(out.size());
    return out;
  };
  const auto all = [](const OGRFeature&) { return true; };

  auto land_geoms = collect("LNDARE", all, &summary.land_features, nullptr);
  burn(*ds, 1, land_geoms, 1, false);
  for (const char* name : {"OBSTRN", "WRECKS", "UWTROC"}) {
    auto hazards = collect(name, all, &summary.hazards, nullptr);
    burn(*ds, 1, hazards, 1, true);
  }
  if (o.draft_m) {
    // Too shallow, or of unknown depth (DRVAL1 missing): not water for this vessel.
    const auto shallow_area = [&](const OGRFeature& f) {
      const double d = field_or_nan(f, "DRVAL1");
      return std::isnan(d) || d < limit;
    };
    for (const char* name : {"DEPARE", "DRGARE"}) {
      auto shallow =
          collect(name, shallow_area, &summary.depth_areas, &summary.shallow_depth_areas);
      burn(*ds, 1, shallow, 1, false);
    }
    auto unsurveyed = collect("UNSARE", all, nullptr, nullptr);
    burn(*ds, 1, unsurveyed, 1, false);
    const auto shallow_sounding = [&](const OGRFeature& f) {
      const double d = field_or_nan(f, "DEPTH");
      return !std::isnan(d) && d < limit;
    };
    auto soundings =
        collect("SOUNDG", shallow_sounding, &summary.soundings, &summary.shallow_soundings);
    burn(*ds, 1, soundings, 1, true);
  } else {
    for (const char* name : {"DEPARE", "DRGARE", "SOUNDG"}) {
      auto* l = src.GetLayerByName(name);
      if (!l) continue;
      (name[0] == 'S' ? summary.soundings : summary.depth_areas) +=
          static_cast<int>(l->GetFeatureCount());
    }
  }
  // M_COVR, CATCOV 1: the area the cell's data covers; elsewhere nothing is known.
  const auto covered = [](const OGRFeature& f) { return field_or_nan(f, "CATCOV") == 1.0; };
  auto coverage = collect("M_COVR", covered, nullptr, &summary.coverage_areas);
  burn(*ds, 2, coverage, 1, false);
  return mask_of(*ds, grid, region, summary.coverage_areas > 0);
}

}  // namespace

chart_make::Region parse_bbox(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (parts.size() != 4 || (!text.empty() && text.back() == ',')) {
    throw ChartImportError("--bbox \"" + text +
                           "\": expected four numbers W,S,E,N in degrees, west and south negative");
  }
  double v[4];
  for (int n = 0; n < 4; ++n) {
    const std::string& part = parts[static_cast<std::size_t>(n)];
    char* end = nullptr;
    v[n] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v[n])) {
      throw ChartImportError("--bbox \"" + text + "\": \"" + part +
                             "\" is not a number of degrees (expected W,S,E,N)");
    }
  }
  chart_make::Region r{v[0], v[2], v[1], v[3]};
  for (const double lon : {r.west, r.east}) {
    if (!(lon >= -180 && lon <= 360))
      throw ChartImportError("--bbox " + text + ": longitude " + num(lon) +
                             " is outside [-180, 360] (expected W,S,E,N, west and south negative, or 0-360 east)");
  }
  chart_make::normalise_longitude_span(r.west, r.east);  // a box across 180 keeps east past it
  if (r.west >= r.east) {
    throw ChartImportError(
        "--bbox " + text + ": west (" + num(r.west) + ") must be less than east (" + num(r.east) +
        "); a box across the antimeridian is written 179.5,S,-179.5,N or 179.5,S,180.5,N");
  }
  if (r.south >= r.north) {
    throw ChartImportError("--bbox " + text + ": south (" + num(r.south) +
                           ") must be less than north (" + num(r.north) + ")");
  }
  if (r.south < -80 || r.north > 84) {
    throw ChartImportError("--bbox " + text +
                           ": UTM covers 80°S to 84°N; a box reaching nearer a pole needs a polar "
                           "stereographic grid, which is not supported");
  }
  return r;
}

chart_make::LandMask import_chart(const ImportOptions& o, ImportSummary* summary_out) {
  if (o.draft_m && !(*o.draft_m > 0 && std::isfinite(*o.draft_m))) {
    fail(o, "--draft " + num(*o.draft_m) + ": must be a positive number of metres");
  }
  if (!(o.safety_depth_m >= 0 && std::isfinite(o.safety_depth_m))) {
    fail(o, "--safety-depth " + num(o.safety_depth_m) + ": must be a number of metres >= 0");
  }
  // The error_code overload: a path the file system refuses (a name over NAME_MAX, a folder
  // without search permission) would otherwise escape as filesystem_error, naming no option.
  std::error_code ec;
  const bool source_exists = std::filesystem::exists(o.source, ec);
  if (ec) fail(o, "cannot be looked up: " + ec.message());
  if (!source_exists) fail(o, "no such file");
  GDALAllRegister();
  QuietGdal quiet;
  GDALDriverH driver =
      GDALIdentifyDriverEx(o.source.c_str(), GDAL_OF_RASTER | GDAL_OF_VECTOR, nullptr, nullptr);
  if (!driver) fail(o, "GDAL cannot open it as a raster or vector file" + QuietGdal::last());
  const bool s57 = EQUAL(GDALGetDriverShortName(driver), "S57");
  // S-57: soundings one feature each with their depth, updates applied (the
  // open options of GDAL's S-57 driver; see the header).
  const char* s57_options[] = {"UPDATES=APPLY", "SPLIT_MULTIPOINT=ON", "ADD_SOUNDG_DEPTH=ON",
                               nullptr};
  Dataset src(GDALDataset::Open(o.source.c_str(),
                                GDAL_OF_RASTER | GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr,
                                s57 ? s57_options : nullptr, nullptr));
  if (!src) fail(o, "GDAL cannot open it as a raster or vector file" + QuietGdal::last());
  ImportSummary summary;
  chart_make::LandMask mask;
  if (s57) {
    mask = import_s57(o, *src, summary);
  } else if (src->GetRasterCount() > 0) {
    mask = import_raster(o, *src, summary);
  } else if (src->GetLayerCount() > 0) {
    mask = import_vector(o, *src, summary);
  } else {
    fail(o, "GDAL opened it (" + std::string(GDALGetDriverShortName(driver)) +
                ") but it has no raster band and no layer");
  }
  if (summary_out) *summary_out = summary;
  return mask;
}

}  // namespace usv::chart_import
