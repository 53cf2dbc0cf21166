// The NavSatFix the simulator publishes on geo charts: at the cell's centre, worked out here from
// the chart's geo block by hand (a degree grid: equal steps of latitude and longitude per cell).
#include "usv/graph/nav_sat_fix.hpp"

#include <gtest/gtest.h>

#include <string>

#include "usv/chart_io/chart_info.hpp"

namespace {

// The degree grid the shipped zhoushan chart was remade from (config/charts/degree/): its cells
// are equal steps of latitude and longitude, so the expected fix can be worked out by hand.
const std::string kChart = std::string(USV_SOURCE_DIR) + "/config/charts/degree/zhoushan.yaml";

TEST(NavSatFix, IsAtTheCellCentreInLatitudeAndLongitude) {
  const auto bounds = usv::chart_io::load_geo_bounds(kChart, 170, 82);
  ASSERT_TRUE(bounds.has_value());
  const usv::geo::GeoReference geo(*bounds, 102.0, kChart);
  for (const usv::core::Cell cell :
       {usv::core::Cell{0, 0}, usv::core::Cell{169, 81}, usv::core::Cell{40, 17}}) {
    const auto fix = usv::graph::nav_sat_fix(geo, cell, 102.0);
    // degree/zhoushan.yaml: west 122.106833, east 122.286833, south 29.817667, north 29.893333, 170x82.
    const double lon = 122.106833 + (cell.x + 0.5) * (122.286833 - 122.106833) / 170;
    const double lat = 29.817667 + (cell.y + 0.5) * (29.893333 - 29.817667) / 82;
    EXPECT_NEAR(fix.latitude(), lat, 1e-9) << cell.x << "," << cell.y;
    EXPECT_NEAR(fix.longitude(), lon, 1e-9) << cell.x << "," << cell.y;
  }
}

TEST(NavSatFix, ReportsAFixWithTheCellsUniformVarianceEastAndNorth) {
  const auto bounds = usv::chart_io::load_geo_bounds(kChart, 170, 82);
  ASSERT_TRUE(bounds.has_value());
  const usv::geo::GeoReference geo(*bounds, 102.0, kChart);
  const auto fix = usv::graph::nav_sat_fix(geo, {3, 4}, 102.0);
  EXPECT_EQ(fix.status().status(), 0);   // STATUS_FIX
  EXPECT_EQ(fix.status().service(), 1);  // SERVICE_GPS
  EXPECT_EQ(fix.altitude(), 0.0);
  EXPECT_DOUBLE_EQ(fix.position_covariance()[0], 102.0 * 102.0 / 12.0);
  EXPECT_DOUBLE_EQ(fix.position_covariance()[4], 102.0 * 102.0 / 12.0);
  EXPECT_EQ(fix.position_covariance()[8], 0.0);
  EXPECT_EQ(fix.position_covariance_type(), 2);  // COVARIANCE_TYPE_DIAGONAL_KNOWN
}

}  // namespace
