// usv chart info's figures: water and its connected areas on a hand-made grid, the true
// cell size of a degree grid against an independent spherical estimate, and bad geo blocks.
#include "usv/chart_io/chart_info.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <opencv2/imgcodecs.hpp>

#include "support/temp_dir.hpp"
#include "usv/config/config_node.hpp"

using namespace usv;

namespace {

const std::string kChartKeys =
    "image: c.png\nresolution: 100\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

// 6 x 4 water with a land wall in column 2 and a land cell at (4,1): two water areas, 8
// cells west of the wall and 11 east of it. Row 0 of the image is the chart's northern edge.
void write_png(const std::filesystem::path& p) {
  cv::Mat img(4, 6, CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < 4; ++r) img.at<std::uint8_t>(r, 2) = 0;
  img.at<std::uint8_t>(1, 4) = 0;
  cv::imwrite(p.string(), img);
}

std::string error_of(const std::filesystem::path& yaml) {
  try {
    chart_io::describe_chart(yaml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const char* const kGoodGeo =
    "geo: {crs: EPSG:4326, west: 21.6, east: 21.606, south: 60.0, north: 60.004, width: 6, "
    "height: 4}\n";

}  // namespace

TEST(ChartInfo, CountsWaterAndItsConnectedAreasLargestFirst) {
  usv::testing::TempDir dir;
  write_png(dir.path() / "c.png");
  const auto info = chart_io::describe_chart(dir.write("c.yaml", kChartKeys));
  EXPECT_EQ(info.width, 6);
  EXPECT_EQ(info.height, 4);
  EXPECT_EQ(info.water_cells, 24 - 4 - 1);
  EXPECT_DOUBLE_EQ(info.water_share, 19.0 / 24.0);
  EXPECT_EQ(info.water_areas, (std::vector<long long>{11, 8}));
  EXPECT_FALSE(info.geo.has_value());
  EXPECT_NE(chart_io::format_chart_info(info).find("geo          none"), std::string::npos);
}

TEST(ChartInfo, ADegreeGridsCellSizeMatchesASphericalEstimate) {
  usv::testing::TempDir dir;
  write_png(dir.path() / "c.png");
  const auto info = chart_io::describe_chart(dir.write("c.yaml", kChartKeys + kGoodGeo));
  ASSERT_TRUE(info.geo && info.cell_size);
  // On a sphere of radius 6371 km: 0.001 degree of longitude at 60° is 55.6 m, of latitude
  // 111.2 m. WGS 84 differs from the sphere by under 1 %.
  const double sphere_deg = 6371000.0 * 3.14159265358979 / 180.0;
  const double ew = 0.001 * sphere_deg * std::cos(60.002 * 3.14159265358979 / 180.0);
  EXPECT_NEAR(info.cell_size->east_west_centre_m, ew, 0.01 * ew);
  EXPECT_NEAR(info.cell_size->north_south_m, 0.001 * sphere_deg, 0.01 * 0.001 * sphere_deg);
  EXPECT_GT(info.cell_size->east_west_south_m, info.cell_size->east_west_north_m);
  // Declared 100 m: east-west cells are ~44 % short of that.
  EXPECT_NEAR(info.cell_size->worst_deviation, 1.0 - info.cell_size->east_west_north_m / 100.0, 1e-9);
  const auto text = chart_io::format_chart_info(info);
  EXPECT_NE(text.find("60°N to 60.004°N, 21.6°E to 21.606°E (EPSG:4326)"), std::string::npos) << text;
  // 100 m declared for cells of ~56 x 111 m: said, with the file and the sizes.
  ASSERT_TRUE(info.resolution_warning);
  EXPECT_NE(info.resolution_warning->find(
                "c.yaml: resolution 100 m, but its geo block makes the cells 56 m "
                "east-west and 111 m north-south on earth (up to 44 % off)"),
            std::string::npos)
      << *info.resolution_warning;
  EXPECT_NE(text.find("warning      "), std::string::npos);
  EXPECT_EQ(chart_io::to_json(info).at("resolution_warning"), *info.resolution_warning);
  // The same for the verbs that only load the chart (eval, suite, train).
  EXPECT_EQ(chart_io::resolution_warning(dir.path() / "c.yaml", 6, 4, 100.0),
            info.resolution_warning);
  write_png(dir.path() / "d.png");
  EXPECT_FALSE(chart_io::resolution_warning(dir.write("d.yaml", kChartKeys), 6, 4, 100.0));
  const auto j = chart_io::to_json(info);
  EXPECT_EQ(j.at("water_areas").size(), 2u);
  EXPECT_DOUBLE_EQ(j.at("geo").at("north").get<double>(), 60.004);
}

TEST(ChartInfo, TheShippedChartsCellsAreWithinOnePercentOfTheirResolution) {
  for (const char* name : {"zhoushan", "kornati", "heldout/turku", "heldout/chiloe"}) {
    const auto info = chart_io::describe_chart(std::string(USV_SOURCE_DIR) + "/config/charts/" + name + ".yaml");
    ASSERT_TRUE(info.cell_size) << name;
    EXPECT_LT(info.cell_size->worst_deviation, 0.01) << name;
    EXPECT_FALSE(info.resolution_warning) << name;
    EXPECT_EQ(std::accumulate(info.water_areas.begin(), info.water_areas.end(), 0LL), info.water_cells) << name;
  }
}

TEST(ChartInfo, ABadGeoBlockIsAnErrorNamingTheKey) {
  usv::testing::TempDir dir;
  write_png(dir.path() / "c.png");
  const auto geo = [&](const std::string& block) {
    return error_of(dir.write("c.yaml", kChartKeys + "geo: {" + block + "}\n"));
  };
  const std::string rest = "south: 60.0, north: 60.004, width: 6, height: 4";
  const std::string lon = "west: 21.6, east: 21.606, ";
  EXPECT_NE(geo("crs: EPSG:3857, " + lon + rest).find("geo.crs: expected EPSG:4326"), std::string::npos);
  EXPECT_NE(geo("crs: EPSG:32634, " + lon + rest).find("geo.x_min: missing required key"), std::string::npos);
  EXPECT_NE(geo("crs: EPSG:32661, x_min: 0, y_min: 0, " + lon + rest).find("geo.crs: no UTM zone 61"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, x_min: 5, " + lon + rest).find("geo.x_min: only a UTM grid has x_min"),
            std::string::npos);
  // Edges that are no coordinates of the zone: x_min 1e12 was taken, and pictures failed in PROJ.
  EXPECT_NE(geo("crs: EPSG:32634, x_min: 1e12, y_min: 6652000, " + lon + rest)
                .find("geo.x_min: the grid's eastings 1000000000000 to 1000000000600 m are not "
                      "within 2,000 km"),
            std::string::npos);
  EXPECT_NE(
      geo("crs: EPSG:32634, x_min: 533000, y_min: 1.9e7, " + lon + rest)
          .find("geo.y_min: the grid's northings 19000000 to 19000400 m pass a pole (UTM zone 34N"),
      std::string::npos);
  EXPECT_NE(
      geo("crs: EPSG:32734, x_min: 533000, y_min: -5e5, " + lon + rest)
          .find("geo.y_min: the grid's northings -500000 to -499600 m pass a pole (UTM zone 34S"),
      std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, west: 21.6, east: 21.5, " + rest).find("geo.east: must be east of west"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, west: -180, east: 360, " + rest)
                .find("geo.east: a chart spans at most 360° of longitude, got -180 to 360"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, " + lon + "south: 60.0, north: 59.0, width: 6, height: 4")
                .find("geo.north: must be north of south"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, " + lon + "south: 60.0, north: 91.0, width: 6, height: 4")
                .find("geo.north: a latitude must be in [-90, 90], got 91"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, " + lon + "south: 60.0, north: 60.004, width: 7, height: 4")
                .find("geo.width: the geo block says 7 x 4 cells but the image has 6 x 4"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, " + lon + rest + ", zone: 34").find("geo.zone: unknown key"),
            std::string::npos);
  EXPECT_NE(geo("crs: EPSG:4326, " + lon + "south: 60.0, width: 6, height: 4").find("geo.north: missing required key"),
            std::string::npos);
}
