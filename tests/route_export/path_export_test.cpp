// GeoJSON and GPX paths, read back through GDAL's own drivers.
#include "usv/route_export/path_export.hpp"

#include <gtest/gtest.h>
#include <ogrsf_frmts.h>

#include "support/temp_dir.hpp"

using namespace usv;

namespace {

eval::EvalReport report_of_two_episodes() {
  eval::EvalReport r;
  r.chart = "turku";
  r.planner = "astar";
  eval::EpisodeRecord a;
  a.index = 0;
  a.start = {1, 1};
  a.goal = {6, 3};
  a.outcome = core::Outcome::kGoal;
  a.path = {{1, 1}, {2, 1}, {3, 1}, {4, 2}, {5, 3}, {6, 3}};  // turns at (3,1) and (5,3)
  a.steps = 5;
  eval::EpisodeRecord b;
  b.index = 1;
  b.start = {9, 9};
  b.goal = {20, 20};
  b.outcome = core::Outcome::kCollision;
  b.path = {{9, 9}};  // blocked at once: a path of one cell
  r.episodes = {a, b};
  return r;
}

chart_io::GeoBounds degree_grid() {
  chart_io::GeoBounds b;
  b.crs = "EPSG:4326";
  b.west = 21.6, b.east = 22.3, b.south = 60.05, b.north = 60.35;
  b.width = 140, b.height = 60;
  return b;
}

struct OgrDataset {
  explicit OgrDataset(const std::filesystem::path& p) {
    GDALAllRegister();
    ds.reset(static_cast<GDALDataset*>(GDALOpenEx(p.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr)));
  }
  std::unique_ptr<GDALDataset> ds;
};

}  // namespace

TEST(TurningPoints, KeepTheEndsAndEveryChangeOfDirection) {
  EXPECT_EQ(route_export::turning_points({{1, 1}, {2, 1}, {3, 1}, {4, 2}, {5, 3}, {6, 3}}),
            (std::vector<core::Cell>{{1, 1}, {3, 1}, {5, 3}, {6, 3}}));
  EXPECT_EQ(route_export::turning_points({{4, 4}}), (std::vector<core::Cell>{{4, 4}}));
  EXPECT_EQ(route_export::turning_points({}), (std::vector<core::Cell>{}));
}

TEST(Gpx, RoundTripsThroughGdalsGpxDriverWithTheSameRoutePoints) {
  usv::testing::TempDir dir;
  const geo::GeoReference geo(degree_grid(), 250, "turku");
  const auto report = report_of_two_episodes();
  const auto out = dir.path() / "run.gpx";
  route_export::write_gpx(report, geo, out);
  OgrDataset gpx(out);
  ASSERT_TRUE(gpx.ds) << "GDAL cannot open " << out;
  OGRLayer* routes = gpx.ds->GetLayerByName("route_points");
  ASSERT_NE(routes, nullptr);
  std::vector<geo::LatLon> expected = geo.cell_centres(route_export::turning_points(report.episodes[0].path));
  const auto single = geo.cell_centres({{9, 9}});
  expected.insert(expected.end(), single.begin(), single.end());
  std::vector<geo::LatLon> read;
  for (auto& feature : *routes) {
    const auto* p = feature->GetGeometryRef()->toPoint();
    read.push_back({p->getY(), p->getX()});
  }
  ASSERT_EQ(read.size(), expected.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_NEAR(read[i].lat, expected[i].lat, 1e-7) << i;
    EXPECT_NEAR(read[i].lon, expected[i].lon, 1e-7) << i;
  }
  OGRLayer* rte = gpx.ds->GetLayerByName("routes");
  ASSERT_NE(rte, nullptr);
  EXPECT_EQ(rte->GetFeatureCount(), 2);
}

TEST(GeoJson, GdalReadsOneLineStringPerEpisodeInLonLat) {
  usv::testing::TempDir dir;
  const geo::GeoReference geo(degree_grid(), 250, "turku");
  const auto report = report_of_two_episodes();
  const auto out = dir.path() / "run.geojson";
  route_export::write_geojson(report, geo, out);
  OgrDataset json(out);
  ASSERT_TRUE(json.ds);
  OGRLayer* layer = json.ds->GetLayer(0);
  ASSERT_EQ(layer->GetFeatureCount(), 2);
  layer->ResetReading();
  std::unique_ptr<OGRFeature> first(layer->GetNextFeature());
  ASSERT_EQ(wkbFlatten(first->GetGeometryRef()->getGeometryType()), wkbLineString);
  const auto* line = first->GetGeometryRef()->toLineString();
  ASSERT_EQ(line->getNumPoints(), 6);
  const auto start = geo.cell_centre({1, 1});
  EXPECT_NEAR(line->getX(0), start.lon, 1e-7);
  EXPECT_NEAR(line->getY(0), start.lat, 1e-7);
  EXPECT_STREQ(first->GetFieldAsString("outcome"), "goal");
  std::unique_ptr<OGRFeature> second(layer->GetNextFeature());
  EXPECT_EQ(wkbFlatten(second->GetGeometryRef()->getGeometryType()), wkbPoint);  // never moved
  EXPECT_STREQ(second->GetFieldAsString("outcome"), "collision");
}

// RFC 7946 3.1.9: a line across the antimeridian is cut there. Before, its segment from
// 179.995 to -179.995 ran the long way round the Earth in every GIS tool.
TEST(GeoJson, APathAcrossTheAntimeridianIsCutThereIntoTwoLines) {
  usv::testing::TempDir dir;
  chart_io::GeoBounds across;
  across.crs = "EPSG:4326";
  across.west = 179.9, across.east = 180.1, across.south = -17.0, across.north = -16.9;
  across.width = 20, across.height = 10;
  const geo::GeoReference geo(across, 1000, "taveuni");
  auto report = report_of_two_episodes();
  report.episodes.resize(1);
  report.episodes[0].path.clear();
  for (int x = 5; x <= 15; ++x) report.episodes[0].path.push_back({x, x / 2});  // crosses 180 between 9 and 10
  const auto out = dir.path() / "run.geojson";
  route_export::write_geojson(report, geo, out);
  OgrDataset json(out);
  ASSERT_TRUE(json.ds);
  OGRLayer* layer = json.ds->GetLayer(0);
  layer->ResetReading();
  std::unique_ptr<OGRFeature> f(layer->GetNextFeature());
  ASSERT_EQ(wkbFlatten(f->GetGeometryRef()->getGeometryType()), wkbMultiLineString);
  const auto* lines = f->GetGeometryRef()->toMultiLineString();
  ASSERT_EQ(lines->getNumGeometries(), 2);
  const OGRLineString* west = lines->getGeometryRef(0);
  const OGRLineString* east = lines->getGeometryRef(1);
  ASSERT_EQ(west->getNumPoints(), 6);  // cells 5..9 and the cut
  ASSERT_EQ(east->getNumPoints(), 7);  // the cut and cells 10..15
  EXPECT_DOUBLE_EQ(west->getX(5), 180.0);
  EXPECT_DOUBLE_EQ(east->getX(0), -180.0);
  EXPECT_DOUBLE_EQ(west->getY(5), east->getY(0));
  // Halfway between the centres of cells 9 and 10 (rows 4 and 5): the cut's latitude.
  const auto a = geo.cell_centre({9, 4}), b = geo.cell_centre({10, 5});
  EXPECT_NEAR(west->getY(5), 0.5 * (a.lat + b.lat), 1e-7);
  for (int i = 0; i < 6; ++i) EXPECT_GT(west->getX(i), 179.9) << i;
  for (int i = 0; i < 7; ++i) EXPECT_LT(east->getX(i), -179.8) << i;
}
