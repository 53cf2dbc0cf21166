// Cells to latitude/longitude and back, on a degree grid and on a UTM grid.
#include "usv/geo/geo_reference.hpp"

#include <gtest/gtest.h>

using namespace usv;

namespace {

chart_io::GeoBounds degree_grid() {
  chart_io::GeoBounds b;
  b.crs = "EPSG:4326";
  b.west = 21.6, b.east = 22.3, b.south = 60.05, b.north = 60.35;
  b.width = 140, b.height = 60;  // 0.005 degrees a cell
  return b;
}

chart_io::GeoBounds utm_grid() {
  chart_io::GeoBounds b;
  b.crs = "EPSG:32651";
  b.utm_zone = 51;
  b.x_min_m = 413610, b.y_min_m = 3298782;
  b.width = 172, b.height = 84;
  b.west = 122.106833, b.east = 122.286833, b.south = 29.817667, b.north = 29.893333;
  return b;
}

}  // namespace

TEST(GeoReference, ADegreeCellCentreIsHalfACellInFromItsCorner) {
  const geo::GeoReference g(degree_grid(), 250, "turku");
  const auto sw = g.cell_centre({0, 0});
  EXPECT_NEAR(sw.lon, 21.6025, 1e-9);
  EXPECT_NEAR(sw.lat, 60.0525, 1e-9);
  const auto ne = g.cell_centre({139, 59});
  EXPECT_NEAR(ne.lon, 22.2975, 1e-9);
  EXPECT_NEAR(ne.lat, 60.3475, 1e-9);
}

TEST(GeoReference, CellAtInvertsCellCentreOnBothKindsOfGrid) {
  const geo::GeoReference degrees(degree_grid(), 250, "turku");
  const geo::GeoReference utm(utm_grid(), 102, "zhoushan_utm");
  for (const core::Cell c : {core::Cell{0, 0}, core::Cell{17, 33}, core::Cell{139, 59}}) {
    EXPECT_EQ(degrees.cell_at(degrees.cell_centre(c)), c);
  }
  for (const core::Cell c : {core::Cell{0, 0}, core::Cell{100, 40}, core::Cell{171, 83}}) {
    EXPECT_EQ(utm.cell_at(utm.cell_centre(c)), c);
  }
}

TEST(GeoReference, UtmCellsAreTheirResolutionApartOnTheGround) {
  const geo::GeoReference utm(utm_grid(), 102, "zhoushan_utm");
  const auto a = utm.cell_centre({10, 40}), b = utm.cell_centre({110, 40});
  // 100 cells of 102 m east: 10.2 km on the grid; on the ground, within UTM's scale factor.
  const double rad = 3.14159265358979 / 180.0;
  const double dx = (b.lon - a.lon) * rad * 6371000.0 * std::cos(a.lat * rad);
  const double dy = (b.lat - a.lat) * rad * 6371000.0;
  EXPECT_NEAR(std::hypot(dx, dy), 10200.0, 0.005 * 10200.0);
  EXPECT_GT(b.lon, a.lon);
}

TEST(GeoReference, APositionOffTheChartIsAnErrorNamingItAndTheBounds) {
  const geo::GeoReference g(degree_grid(), 250, "turku");
  try {
    g.cell_at({59.0, 21.9});
    FAIL() << "accepted a position south of the chart";
  } catch (const geo::GeoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("59.000000, 21.900000 (lat, lon) is off the chart turku"), std::string::npos) << m;
    EXPECT_NE(m.find("60.050000 to 60.350000 N"), std::string::npos) << m;
  }
  EXPECT_THROW(g.cell_at({60.1, 22.3}), geo::GeoError);  // the eastern edge is outside
}
