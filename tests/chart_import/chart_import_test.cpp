// usv chart import: rasters, vectors and S-57 cells that the tests write with GDAL, read
// back onto UTM grids, cell by cell at known positions; and every bad input named.
#include "usv/chart_import/chart_import.hpp"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "s57_fixture.hpp"
#include "support/error_of.hpp"
#include "support/temp_dir.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/geo/geo_reference.hpp"

using namespace usv;
using usv::testing::error_of;
using usv::testing::S57Feature;

namespace {

// 1 if the cell holding (lon, lat) is an obstacle, 0 if water, -1 if off the grid.
int at(const chart_make::LandMask& m, double lon, double lat) {
  const geo::UtmProjection utm(m.grid.epsg);
  std::vector<double> x{lon}, y{lat};
  utm.to_utm(x, y);
  const int col = static_cast<int>(std::floor((x[0] - m.grid.x_min_m) / m.grid.cell_m));
  const int row =
      m.grid.height - 1 - static_cast<int>(std::floor((y[0] - m.grid.y_min_m) / m.grid.cell_m));
  if (col < 0 || row < 0 || col >= m.grid.width || row >= m.grid.height) return -1;
  return m.land[static_cast<std::size_t>(row) * m.grid.width + col];
}

using Ring = std::vector<std::pair<double, double>>;
Ring box(double w, double s, double e, double n) { return {{w, s}, {e, s}, {e, n}, {w, n}}; }

// A strip of coast off 10°E, 59°N (UTM 32N): land west of 10.01°E, a shallow depth area
// (2 m) to 10.03°E, deep water (10 m) to 10.07°E, data coverage only to 10.06°E, a wreck,
// two soundings (3 m and 15 m) in the deep water.
std::vector<S57Feature> coast() {
  return {{"LNDARE", box(10.0, 59.0, 10.01, 59.02), {}},
          {"DEPARE", box(10.01, 59.0, 10.03, 59.02), {{"DRVAL1", 2}, {"DRVAL2", 5}}},
          {"DEPARE", box(10.03, 59.0, 10.07, 59.02), {{"DRVAL1", 10}, {"DRVAL2", 20}}},
          {"M_COVR", box(10.0, 59.0, 10.06, 59.02), {{"CATCOV", 1}}},
          {"WRECKS", {{10.045, 59.01}}, {}}};
}
const std::vector<usv::testing::S57Sounding> kSoundings{{10.05, 59.005, 3.0},
                                                        {10.05, 59.015, 15.0}};

chart_import::ImportOptions options(const std::filesystem::path& source, double cell = 50) {
  chart_import::ImportOptions o;
  o.source = source;
  o.cell_m = cell;
  return o;
}

void write_geotiff(const std::string& path, int epsg, double x0, double y_top, double pixel, int w,
                   int h, const std::vector<float>& values,
                   std::optional<double> nodata = std::nullopt) {
  GDALAllRegister();
  auto* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.c_str(), w, h, 1,
                                                                      GDT_Float32, nullptr);
  double gt[6] = {x0, pixel, 0, y_top, 0, -pixel};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(epsg);
  ds->SetSpatialRef(&srs);
  if (nodata) ds->GetRasterBand(1)->SetNoDataValue(*nodata);
  auto err = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, const_cast<float*>(values.data()),
                                            w, h, GDT_Float32, 0, 0);
  GDALClose(ds);
  ASSERT_EQ(err, CE_None);
}

// A GeoPackage of two polygon layers, `land` (an island) and `anchorage`, in EPSG:4326.
void write_gpkg(const std::string& path) {
  GDALAllRegister();
  auto* ds = GetGDALDriverManager()->GetDriverByName("GPKG")->Create(path.c_str(), 0, 0, 0,
                                                                     GDT_Unknown, nullptr);
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  for (const auto& [name, ring] : {std::pair{"land", box(10.02, 59.005, 10.03, 59.01)},
                                   std::pair{"anchorage", box(10.04, 59.005, 10.05, 59.01)}}) {
    auto* layer = ds->CreateLayer(name, &wgs84, wkbPolygon);
    OGRFeature f(layer->GetLayerDefn());
    OGRLinearRing r;
    for (const auto& [lon, lat] : ring) r.addPoint(lon, lat);
    r.closeRings();
    OGRPolygon p;
    p.addRing(&r);
    f.SetGeometry(&p);
    ASSERT_EQ(layer->CreateFeature(&f), OGRERR_NONE);
  }
  // A point layer: it holds no land, and it widens the extent to the whole test box.
  auto* points = ds->CreateLayer("buoys", &wgs84, wkbPoint);
  for (const auto& [lon, lat] : Ring{{10.0, 59.0}, {10.06, 59.02}}) {
    OGRFeature f(points->GetLayerDefn());
    OGRPoint pt(lon, lat);
    f.SetGeometry(&pt);
    ASSERT_EQ(points->CreateFeature(&f), OGRERR_NONE);
  }
  GDALClose(ds);
}

}  // namespace

TEST(ParseBbox, ReadsWestSouthEastNorth) {
  const auto r = chart_import::parse_bbox("10,59,10.06,59.02");
  EXPECT_DOUBLE_EQ(r.west, 10);
  EXPECT_DOUBLE_EQ(r.south, 59);
  EXPECT_DOUBLE_EQ(r.east, 10.06);
  EXPECT_DOUBLE_EQ(r.north, 59.02);
}

TEST(ParseBbox, TakesABoxAcrossTheAntimeridianEitherWay) {
  for (const char* text : {"179.7,-17.1,-179.7,-16.6", "179.7,-17.1,180.3,-16.6"}) {
    const auto r = chart_import::parse_bbox(text);
    EXPECT_DOUBLE_EQ(r.west, 179.7) << text;
    EXPECT_DOUBLE_EQ(r.east, 180.3) << text;
  }
}

TEST(ParseBbox, RefusesAnEmptyBoxOrOneAtAPole) {
  EXPECT_NE(error_of([] { chart_import::parse_bbox("20,50,10,51"); })
                .find("west (20) must be less than east (10); a box across the antimeridian is written"),
            std::string::npos);
  EXPECT_NE(error_of([] { chart_import::parse_bbox("-190,50,10,51"); }).find("longitude -190 is outside [-180, 360]"),
            std::string::npos);
  EXPECT_NE(
      error_of([] { chart_import::parse_bbox("10,80,20,86"); }).find("UTM covers 80°S to 84°N"),
      std::string::npos);
  EXPECT_NE(error_of([] { chart_import::parse_bbox("10,-90,20,-81"); }).find("UTM covers"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              chart_import::parse_bbox("10,59,10.06");
            }).find("expected four numbers W,S,E,N"),
            std::string::npos);
  EXPECT_NE(
      error_of([] { chart_import::parse_bbox("10,5x,11,60"); }).find("\"5x\" is not a number"),
      std::string::npos);
}

TEST(ImportS57, LandHazardsAndCoverageAreObstaclesAndShallowWaterIsNotWithoutADraft) {
  usv::testing::TempDir dir;
  usv::testing::write_s57(dir.file("NO5TEST.000"), coast(), kSoundings);
  chart_import::ImportSummary s;
  const auto m = chart_import::import_chart(options(dir.file("NO5TEST.000")), &s);
  EXPECT_EQ(m.grid.epsg, 32632);
  EXPECT_DOUBLE_EQ(m.grid.cell_m, 50);
  EXPECT_EQ(s.kind, chart_import::SourceKind::kS57);
  EXPECT_EQ(s.land_features, 1);
  EXPECT_EQ(s.depth_areas, 2);
  EXPECT_EQ(s.soundings, 2);
  EXPECT_EQ(s.hazards, 1);
  EXPECT_EQ(s.coverage_areas, 1);
  EXPECT_EQ(s.updates_applied, 0);
  EXPECT_EQ(at(m, 10.005, 59.01), 1);  // land
  EXPECT_EQ(at(m, 10.02, 59.01), 0);   // 2 m water: no draft given, so water
  EXPECT_EQ(at(m, 10.04, 59.01), 0);   // deep water
  EXPECT_EQ(at(m, 10.045, 59.01), 1);  // the wreck's cell
  EXPECT_EQ(at(m, 10.05, 59.005), 0);  // a 3 m sounding: no draft
  EXPECT_EQ(at(m, 10.065, 59.01), 1);  // charted depth, but outside M_COVR: unknown
}

TEST(ImportS57, ADraftPlusSafetyDepthBelowDrval1OrASoundingMakesItsCellsObstacles) {
  usv::testing::TempDir dir;
  usv::testing::write_s57(dir.file("NO5TEST.000"), coast(), kSoundings);
  auto o = options(dir.file("NO5TEST.000"));
  o.draft_m = 1.5;
  chart_import::ImportSummary s;
  auto m = chart_import::import_chart(o, &s);
  EXPECT_EQ(at(m, 10.02, 59.01), 0);  // 2 m >= 1.5 m
  EXPECT_EQ(at(m, 10.05, 59.005), 0);
  EXPECT_EQ(s.shallow_depth_areas, 0);
  EXPECT_EQ(s.soundings, 2);

  o.safety_depth_m = 1.0;  // 2 m < 2.5 m
  m = chart_import::import_chart(o, &s);
  EXPECT_EQ(at(m, 10.02, 59.01), 1);
  EXPECT_EQ(at(m, 10.04, 59.01), 0);
  EXPECT_EQ(at(m, 10.05, 59.005), 0);  // 3 m >= 2.5 m
  EXPECT_EQ(s.shallow_depth_areas, 1);

  o.draft_m = 4.0;
  o.safety_depth_m = 0.0;  // the 3 m sounding is now too shallow, the 15 m one is not
  m = chart_import::import_chart(o, &s);
  EXPECT_EQ(at(m, 10.05, 59.005), 1);
  EXPECT_EQ(at(m, 10.05, 59.015), 0);
  EXPECT_EQ(at(m, 10.04, 59.01), 0);  // 10 m depth area
  EXPECT_EQ(s.shallow_soundings, 1);
}

TEST(ImportS57, AnUpdateFileBesideTheCellIsApplied) {
  usv::testing::TempDir dir;
  usv::testing::write_s57(dir.file("NO5TEST.000"), coast(), kSoundings);
  const auto before = chart_import::import_chart(options(dir.file("NO5TEST.000")));
  EXPECT_EQ(at(before, 10.04, 59.015), 0);
  // Update 1 inserts an obstruction (GDAL's writer makes only inserting records).
  usv::testing::write_s57(dir.file("NO5TEST.001"), {{"OBSTRN", {{10.04, 59.015}}, {}}}, {}, 1,
                          1000);
  chart_import::ImportSummary s;
  const auto after = chart_import::import_chart(options(dir.file("NO5TEST.000")), &s);
  EXPECT_EQ(s.updates_applied, 1);
  EXPECT_EQ(s.hazards, 2);
  EXPECT_EQ(at(after, 10.04, 59.015), 1);
}

TEST(ImportS57, WritesAChartTheChartLoaderReadsWithItsGeoBlock) {
  usv::testing::TempDir dir;
  usv::testing::write_s57(dir.file("NO5TEST.000"), coast(), kSoundings);
  const auto m = chart_import::import_chart(options(dir.file("NO5TEST.000")));
  const auto yaml = dir.path() / "enc.yaml";
  chart_make::write_chart(m, yaml, "usv chart import NO5TEST.000 --cell 50 -o enc.yaml",
                          "NO5TEST.000 (GDAL/OGR)");
  const auto info = chart_io::describe_chart(yaml);
  EXPECT_EQ(info.width, m.grid.width);
  EXPECT_EQ(info.height, m.grid.height);
  ASSERT_TRUE(info.geo && info.geo->utm());
  EXPECT_EQ(info.geo->crs, "EPSG:32632");
  EXPECT_NEAR(info.water_share, 1.0 - m.land_share(), 1e-12);
  // 0.07° of longitude at 59°N is ~4.0 km, 0.02° of latitude 2.2 km: ~81 x ~45 cells of 50 m.
  EXPECT_NEAR(m.grid.width, 81, 3);
  EXPECT_NEAR(m.grid.height, 45, 3);
}

TEST(ImportS57, RefusesACellWithoutLandOrDepthAreas) {
  usv::testing::TempDir dir;
  usv::testing::write_s57(dir.file("EMPTY.000"), {{"WRECKS", {{10.045, 59.01}}, {}}});
  const auto e = error_of([&] { chart_import::import_chart(options(dir.file("EMPTY.000"))); });
  EXPECT_NE(e.find("EMPTY.000: an S-57 cell without land (LNDARE) or depth areas"),
            std::string::npos)
      << e;
}

TEST(ImportVector, PolygonsOfEveryLayerAreLandOrOfTheNamedLayerOnly) {
  usv::testing::TempDir dir;
  write_gpkg(dir.file("coast.gpkg"));
  chart_import::ImportSummary s;
  auto m = chart_import::import_chart(options(dir.file("coast.gpkg")), &s);
  EXPECT_EQ(s.land_features, 2);
  EXPECT_EQ(at(m, 10.025, 59.0075), 1);
  EXPECT_EQ(at(m, 10.045, 59.0075), 1);
  EXPECT_EQ(at(m, 10.035, 59.0075), 0);
  EXPECT_EQ(at(m, 10.0, 59.0), 0);  // a buoy: points are not land
  auto o = options(dir.file("coast.gpkg"));
  o.layer = "land";
  m = chart_import::import_chart(o, &s);
  EXPECT_EQ(s.land_features, 1);
  EXPECT_EQ(at(m, 10.025, 59.0075), 1);
  EXPECT_EQ(at(m, 10.045, 59.0075), 0);
}

TEST(ImportVector, ReadsGeoJsonAndCropsToTheBbox) {
  usv::testing::TempDir dir;
  const auto path = dir.write("island.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
     "coordinates": [[[10.0, 59.0], [10.02, 59.0], [10.02, 59.01], [10.0, 59.01], [10.0, 59.0]]]}}]})");
  auto o = options(path, 20);
  o.bbox = chart_import::parse_bbox("10.01,59.0,10.05,59.02");
  const auto m = chart_import::import_chart(o);
  EXPECT_EQ(at(m, 10.015, 59.005), 1);
  EXPECT_EQ(at(m, 10.03, 59.005), 0);
  EXPECT_EQ(at(m, 10.015, 59.015), 0);
  EXPECT_EQ(at(m, 10.005, 59.005), -1);  // west of the box
  EXPECT_DOUBLE_EQ(m.region.east, 10.05);
}

TEST(ImportRaster, AGeographicGeoTiffIsLandAboveTheThresholdAndNodataIsAnObstacle) {
  usv::testing::TempDir dir;
  // 6 x 2 pixels of 0.01° from 10°E, 59.02°N: values 0 0 1 0 5 -9 / 0 0 0 0 0 0
  // (-9 is nodata).
  write_geotiff(dir.file("mask.tif"), 4326, 10.0, 59.02, 0.01, 6, 2,
                {0, 0, 1, 0, 5, -9, 0, 0, 0, 0, 0, 0}, -9.0);
  chart_import::ImportSummary s;
  auto m = chart_import::import_chart(options(dir.file("mask.tif")), &s);
  EXPECT_EQ(s.kind, chart_import::SourceKind::kRaster);
  EXPECT_EQ(at(m, 10.025, 59.015), 1);
  EXPECT_EQ(at(m, 10.045, 59.015), 1);
  EXPECT_EQ(at(m, 10.055, 59.015), 1);  // nodata
  EXPECT_EQ(at(m, 10.035, 59.015), 0);
  EXPECT_EQ(at(m, 10.025, 59.005), 0);
  auto o = options(dir.file("mask.tif"));
  o.raster_threshold = 2;
  m = chart_import::import_chart(o);
  EXPECT_EQ(at(m, 10.025, 59.015), 0);  // 1 is not above 2
  EXPECT_EQ(at(m, 10.045, 59.015), 1);
}

TEST(ImportRaster, AProjectedGeoTiffTakesItsPixelAsTheDefaultCell) {
  usv::testing::TempDir dir;
  // UTM 32N, 100 m pixels, 40 x 20: the east half land.
  std::vector<float> v(800, 0);
  for (int r = 0; r < 20; ++r) {
    for (int c = 20; c < 40; ++c) v[r * 40 + c] = 1;
  }
  write_geotiff(dir.file("utm.tif"), 32632, 560000, 6542000, 100, 40, 20, v);
  chart_import::ImportOptions o;
  o.source = dir.file("utm.tif");
  const auto m = chart_import::import_chart(o);
  EXPECT_DOUBLE_EQ(m.grid.cell_m, 100);
  EXPECT_EQ(m.grid.epsg, 32632);
  EXPECT_NEAR(m.land_share(), 0.5,
              0.08);  // the grid is the lon/lat box of the raster, a little wider
}

TEST(ImportChart, NamesTheInputItCannotUse) {
  usv::testing::TempDir dir;
  const auto junk = dir.write("junk.tif", "this is not a GeoTIFF");
  EXPECT_NE(error_of([&] {
              chart_import::import_chart(options(junk));
            }).find("junk.tif: GDAL cannot open it"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              chart_import::import_chart(options(dir.file("none.geojson")));
            }).find("none.geojson: no such file"),
            std::string::npos);
  write_gpkg(dir.file("coast.gpkg"));
  auto o = options(dir.file("coast.gpkg"));
  o.layer = "harbour";
  EXPECT_NE(error_of([&] {
              chart_import::import_chart(o);
            }).find("coast.gpkg: no layer named \"harbour\" (layers: land, anchorage, buoys)"),
            std::string::npos)
      << error_of([&] { chart_import::import_chart(o); });
  o.layer = "buoys";
  const auto no_polygons = error_of([&] { chart_import::import_chart(o); });
  EXPECT_NE(no_polygons.find("coast.gpkg: layer buoys has no polygons"), std::string::npos)
      << no_polygons;
  o.layer = "";
  o.bbox = chart_import::parse_bbox("20,59,21,60");
  const auto outside = error_of([&] { chart_import::import_chart(o); });
  EXPECT_NE(
      outside.find(
          "coast.gpkg: --bbox 20,59,21,60 lies outside the data, which spans 10,59,10.06,59.02"),
      std::string::npos)
      << outside;
  o.bbox.reset();
  o.cell_m = 5000;
  const auto empty = error_of([&] { chart_import::import_chart(o); });
  EXPECT_NE(empty.find("coast.gpkg: box 10,59,10.06,59.02 (W,S,E,N): --cell 5000"),
            std::string::npos)
      << empty;
  EXPECT_NE(empty.find("choose a smaller cell"), std::string::npos) << empty;
  o.cell_m = 0.5;
  EXPECT_NE(error_of([&] { chart_import::import_chart(o); }).find("choose a larger cell"),
            std::string::npos);
  o.cell_m = 50;
  o.draft_m = 3;
  EXPECT_NE(error_of([&] { chart_import::import_chart(o); }).find("--draft needs depth areas"),
            std::string::npos);
}

// std::filesystem::exists threw filesystem_error for a source name longer than NAME_MAX (255
// bytes), which named no input. A path through a regular file is simply not there.
TEST(ImportChart, ASourcePathTheFileSystemRefusesIsAnErrorNamingIt) {
  usv::testing::TempDir dir;
  const auto too_long = dir.file(std::string(300, 's') + ".tif");
  EXPECT_EQ(error_of<chart_import::ChartImportError>(
                [&] { chart_import::import_chart(options(too_long)); }),
            too_long + ": cannot be looked up: File name too long");
  const auto through_a_file = dir.write("notes.txt", "not a folder").string() + "/c.tif";
  EXPECT_EQ(error_of<chart_import::ChartImportError>(
                [&] { chart_import::import_chart(options(through_a_file)); }),
            through_a_file + ": no such file");
}

// A square of land 0.2° x 0.1° across 180°, cut there into two polygons as RFC 7946 asks.
constexpr const char* kSquareAcrossTheAntimeridian = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [
      [[[179.9, -17.0], [180.0, -17.0], [180.0, -16.9], [179.9, -16.9], [179.9, -17.0]]],
      [[[-180.0, -17.0], [-179.9, -17.0], [-179.9, -16.9], [-180.0, -16.9], [-180.0, -17.0]]]]}}]})";

TEST(ImportChart, RefusesDataAcrossTheAntimeridianWithoutABbox) {
  usv::testing::TempDir dir;
  const auto path = dir.write("dateline.geojson", kSquareAcrossTheAntimeridian);
  const auto e = error_of([&] { chart_import::import_chart(options(path)); });
  EXPECT_NE(
      e.find("dateline.geojson: the data spans longitudes -180 to 180, across the antimeridian"),
      std::string::npos)
      << e;
}

// With a box across the antimeridian the two halves of the data, written at 179.9..180 and
// -180..-179.9 as RFC 7946 asks, are one piece of land on one UTM grid. Before, the box
// was refused; and a box that lies east of 180 must still overlap data written at -180.
TEST(ImportChart, ABboxAcrossTheAntimeridianTakesTheLandOnBothSides) {
  usv::testing::TempDir dir;
  const auto path = dir.write("dateline.geojson", kSquareAcrossTheAntimeridian);
  for (const char* box : {"179.8,-17.1,-179.8,-16.8", "179.8,-17.1,180.2,-16.8"}) {
    auto o = options(path);
    o.bbox = chart_import::parse_bbox(box);
    o.cell_m = 500;
    const auto made = chart_import::import_chart(o);
    const auto& g = made.grid;
    EXPECT_EQ(g.zone, 1) << box;  // the zone of 180° (centre -180 after the turn)
    // Land is the square 0.2° x 0.1° (~21 x 11 km) of the two halves: ~1 of 6 of the box.
    EXPECT_NEAR(made.land_share(), 0.21 * 0.1 / (0.4 * 0.3), 0.03) << box;
    // Both halves: land in the row through the square's middle, 5 km either side of 180°.
    const geo::UtmProjection utm(g.epsg);
    std::vector<double> x{179.95, -179.95}, y{-16.95, -16.95};
    utm.to_utm(x, y);
    for (int i = 0; i < 2; ++i) {
      const int col = static_cast<int>((x[i] - g.x_min_m) / g.cell_m);
      const int row = g.height - 1 - static_cast<int>((y[i] - g.y_min_m) / g.cell_m);
      EXPECT_EQ(made.land[static_cast<std::size_t>(row) * g.width + col], 1) << box << " side " << i;
    }
  }
}

// A geographic raster of the Pacific in 0-360 longitudes, 179.8..180.2 E at 0.01°, with a
// land square 179.9..180.1 x -17.0..-16.9 across 180. Before, the cells east of 180 came
// out of PROJ at -179.x, off the raster's columns, so they were obstacles of no data; and
// without a --bbox the raster's extent (east 180.2) was refused as across the antimeridian.
void write_raster_across_the_antimeridian(const std::string& path) {
  constexpr int w = 40, h = 30;
  std::vector<float> v(w * h, 0);
  for (int r = 10; r < 20; ++r) {
    for (int c = 10; c < 30; ++c) v[r * w + c] = 1;
  }
  write_geotiff(path, 4326, 179.8, -16.8, 0.01, w, h, v);
}

TEST(ImportRaster, ARasterInPacificLongitudesTakesTheLandOnBothSidesOfTheAntimeridian) {
  usv::testing::TempDir dir;
  write_raster_across_the_antimeridian(dir.file("pacific.tif"));
  struct Case {
    std::optional<std::string> bbox;
    double east;  // the chart's, past 180
  };
  for (const Case& c : {Case{std::nullopt, 180.2}, Case{"179.8,-17.1,-179.8,-16.8", 180.2},
                        Case{"179.85,-17.05,180.15,-16.85", 180.15}}) {
    auto o = options(dir.file("pacific.tif"), 250);
    if (c.bbox) o.bbox = chart_import::parse_bbox(*c.bbox);
    const std::string label = c.bbox.value_or("no --bbox");
    const auto m = chart_import::import_chart(o);
    EXPECT_EQ(m.grid.zone, 1) << label;
    EXPECT_NEAR(m.region.east, c.east, 1e-9) << label;
    for (const double lon : {179.95, -179.95, 180.05}) {
      EXPECT_EQ(at(m, lon, -16.95), 1) << label << ", lon " << lon;  // the square, both sides
      EXPECT_EQ(at(m, lon, -16.87), 0) << label << ", lon " << lon;  // water north of it
    }
  }
}

// A raster wholly east of 180 in 0-360 longitudes (199.8..200.2, i.e. 160.2..159.8 W): its
// extent, or a box written either way, is the same place at -160.
TEST(ImportRaster, ARasterEastOf180InPacificLongitudesIsReadAtMinus160) {
  usv::testing::TempDir dir;
  constexpr int w = 20, h = 10;
  std::vector<float> v(w * h, 0);
  for (int c = 0; c < 10; ++c) v[5 * w + c] = 1;  // a strip of land in the raster's west half
  write_geotiff(dir.file("east.tif"), 4326, 199.8, -16.8, 0.02, w, h, v);
  for (const std::optional<std::string>& box :
       {std::optional<std::string>{}, std::optional<std::string>{"-160.2,-17.0,-159.8,-16.6"},
        std::optional<std::string>{"199.8,-17.0,200.2,-16.6"}}) {
    auto o = options(dir.file("east.tif"), 250);
    if (box) o.bbox = chart_import::parse_bbox(*box);
    const std::string label = box.value_or("no --bbox");
    const auto m = chart_import::import_chart(o);
    EXPECT_NEAR(m.region.west, -160.2, 1e-9) << label;
    EXPECT_EQ(at(m, -160.1, -16.91), 1) << label;
    EXPECT_EQ(at(m, -159.9, -16.91), 0) << label;
    EXPECT_EQ(at(m, -160.1, -16.85), 0) << label;
  }
}
