// usv chart make: regions, UTM grids, and a real chart of the paper's Zhoushan waters made
// from GSHHG, checked against the degree chart made there by tools/make_gshhg_chart.sh.
#include "usv/chart_make/gshhg_chart.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "support/error_of.hpp"
#include "support/temp_dir.hpp"
#include "usv/chart_io/chart_info.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/process/child.hpp"

using namespace usv;

namespace {

using usv::testing::error_of;

const chart_make::Region kZhoushan{122.106833, 122.286833, 29.817667, 29.893333};

}  // namespace

TEST(ParseRegion, ReadsWestEastSouthNorth) {
  const auto r = chart_make::parse_region("-73.9/-73.3/-42.6/-42.2");
  EXPECT_DOUBLE_EQ(r.west, -73.9);
  EXPECT_DOUBLE_EQ(r.east, -73.3);
  EXPECT_DOUBLE_EQ(r.south, -42.6);
  EXPECT_DOUBLE_EQ(r.north, -42.2);
}

TEST(ParseRegion, RejectsWhatAUtmGridCannotHold) {
  // West east of east is a region across the antimeridian only if that makes it at most
  // 180° wide; 20/10 is a slip, not 350° of longitude.
  EXPECT_NE(error_of([] { chart_make::parse_region("20/10/50/51"); })
                .find("west (20) must be less than east (10); a region across the antimeridian is written"),
            std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/20/80/86"); }).find("UTM covers 80°S to 84°N"), std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/20/-85/-81"); }).find("UTM covers"), std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/20/51/50"); }).find("south (51) must be less than north (50)"),
            std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/20/50"); }).find("expected four numbers W/E/S/N"), std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/20/50/51/52"); }).find("expected four numbers"), std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("10/2x/50/51"); }).find("\"2x\" is not a number"), std::string::npos);
  EXPECT_NE(error_of([] { chart_make::parse_region("-190/20/50/51"); }).find("longitude -190 is outside [-180, 360]"),
            std::string::npos);
}

// Taveuni (Fiji) lies across the 180th meridian: GMT writes such a region 179.7/180.3, and
// people also write 179.7/-179.7; both are one region with east past 180.
TEST(ParseRegion, TakesARegionAcrossTheAntimeridianEitherWay) {
  for (const char* text : {"179.7/180.3/-17.1/-16.6", "179.7/-179.7/-17.1/-16.6"}) {
    const auto r = chart_make::parse_region(text);
    EXPECT_DOUBLE_EQ(r.west, 179.7) << text;
    EXPECT_DOUBLE_EQ(r.east, 180.3) << text;
  }
  const auto pacific = chart_make::parse_region("185/190/50/51");  // 0-360 longitudes
  EXPECT_DOUBLE_EQ(pacific.west, -175);
  EXPECT_DOUBLE_EQ(pacific.east, -170);
}

// UTM is the same in every zone, so a region 3° west of its zone's central meridian has
// the same grid in zone 1 (across the antimeridian, -177° central) as in zone 32 (9°).
TEST(PlanUtmGrid, ARegionAcrossTheAntimeridianHasTheGridOfTheSameRegionInAnotherZone) {
  const auto across = chart_make::plan_utm_grid(chart_make::parse_region("179.9/-179.9/-17.1/-16.9"), 100);
  const auto same = chart_make::plan_utm_grid(chart_make::parse_region("5.9/6.1/-17.1/-16.9"), 100);
  EXPECT_EQ(across.zone, 1);
  EXPECT_EQ(across.epsg, 32701);
  EXPECT_EQ(same.zone, 32);
  EXPECT_EQ(across.width, same.width);
  EXPECT_EQ(across.height, same.height);
  EXPECT_DOUBLE_EQ(across.x_min_m, same.x_min_m);
  EXPECT_DOUBLE_EQ(across.y_min_m, same.y_min_m);
}

TEST(PlanUtmGrid, TakesTheZoneOfTheCentreAndSquareWholeCells) {
  const auto g = chart_make::plan_utm_grid(kZhoushan, 102);
  EXPECT_EQ(g.zone, 51);
  EXPECT_TRUE(g.north);
  EXPECT_EQ(g.epsg, 32651);
  // 0.18° of longitude at 29.85°N is 17.4 km, 0.0757° of latitude 8.4 km: ~171 x ~83 cells
  // plus the snap to whole cells and the bounding box of the projected region.
  EXPECT_NEAR(g.width, 171, 3);
  EXPECT_NEAR(g.height, 83, 3);
  EXPECT_DOUBLE_EQ(std::fmod(g.x_min_m, 102.0), 0.0);
  const auto south = chart_make::plan_utm_grid(chart_make::parse_region("-73.9/-73.3/-42.6/-42.2"), 250);
  EXPECT_EQ(south.zone, 18);
  EXPECT_FALSE(south.north);
  EXPECT_EQ(south.epsg, 32718);
}

TEST(PlanUtmGrid, RefusesAnEmptyOrHugeGridNamingItsSize) {
  EXPECT_NE(error_of([] { chart_make::plan_utm_grid(kZhoushan, 0); }).find("--cell 0: must be a positive"),
            std::string::npos);
  EXPECT_NE(error_of([] { chart_make::plan_utm_grid(kZhoushan, 50000); }).find("choose a smaller cell"),
            std::string::npos);
  const auto huge = error_of([] { chart_make::plan_utm_grid(kZhoushan, 2, 4096); });
  EXPECT_NE(huge.find("cells; a chart must have 2 to 4096 cells a side (choose a larger cell)"), std::string::npos) << huge;
}

// Transverse Mercator runs to infinity 90° off its meridian: a box of every longitude made a
// chart 2,300 km wide, and one of 358° failed inside PROJ with no name to it.
TEST(PlanUtmGrid, RefusesARegionWiderThanOneUtmGridHolds) {
  const auto wide = error_of(
      [] { chart_make::plan_utm_grid(chart_make::parse_region("-180/180/-80/80"), 80000); });
  EXPECT_NE(
      wide.find(
          "the region -180/180/-80/80 spans 360° of longitude; one UTM grid holds at most 30°"),
      std::string::npos)
      << wide;
  EXPECT_NE(error_of([] {
              chart_make::plan_utm_grid(chart_make::parse_region("0/30.5/50/51"), 5000);
            }).find("spans 30.5° of longitude"),
            std::string::npos);
  // Across the antimeridian the span is the short way round.
  EXPECT_EQ(chart_make::plan_utm_grid(chart_make::parse_region("170/-170/50/60"), 5000).zone, 1);
  EXPECT_EQ(chart_make::plan_utm_grid(chart_make::parse_region("0/30/50/51"), 5000).zone, 33);
}

TEST(MakeLandMask, ZhoushanOnUtmHasTheLandOfTheDegreeChart) {
  usv::testing::TempDir dir;
  const auto grid = chart_make::plan_utm_grid(kZhoushan, 102);
  const auto mask = chart_make::make_land_mask(kZhoushan, grid);
  const auto yaml = dir.path() / "zhoushan_utm.yaml";
  chart_make::write_chart(mask, yaml, "usv chart make --region ... --cell 102 -o zhoushan_utm.yaml");

  const auto made = chart_io::describe_chart(yaml);
  const auto shipped = chart_io::describe_chart(std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml");
  EXPECT_EQ(made.width, grid.width);
  EXPECT_DOUBLE_EQ(made.resolution_m, 102.0);
  // The same coast on two grids: water shares within a point, one water area each.
  EXPECT_NEAR(made.water_share, shipped.water_share, 0.01);
  EXPECT_EQ(made.water_areas.size(), shipped.water_areas.size());
  ASSERT_TRUE(made.geo && made.geo->utm());
  EXPECT_EQ(made.geo->crs, "EPSG:32651");
  EXPECT_DOUBLE_EQ(made.geo->x_min_m, grid.x_min_m);
  // UTM's scale factor near the central meridian of zone 51 (123°E): ~0.04 %.
  EXPECT_LT(made.cell_size->worst_deviation, 0.001);
  EXPECT_NEAR(mask.land_share(), 1.0 - made.water_share, 1e-12);
}

// GMT takes much longer over a large box in one piece than in tiles, so the fine mask is made
// in tiles, several at once; each pixel is rasterised on its own, so the chart must not depend
// on either (every shipped chart remade with 97-pixel tiles is byte for byte the same, too).
TEST(MakeLandMask, TheSameMaskInTilesOfAnySizeAndAnyNumberAtOnce) {
  const auto grid = chart_make::plan_utm_grid(kZhoushan, 102);
  const auto whole = chart_make::make_land_mask(kZhoushan, grid);
  std::vector<std::pair<int, int>> reports;
  chart_make::MaskOptions tiled;
  tiled.jobs = 3;
  tiled.tile_pixels = 211;
  tiled.on_tile = [&](int done, int total) { reports.emplace_back(done, total); };
  const auto in_tiles = chart_make::make_land_mask(kZhoushan, grid, tiled);
  EXPECT_EQ(in_tiles.land, whole.land);
  EXPECT_GT(whole.land_share(), 0.1);
  // 172 x 84 cells, 4 fine pixels a side each (and one more each side): 4 x 2 tiles of 211.
  ASSERT_EQ(reports.size(), 9u);
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_EQ(reports[i], std::make_pair(static_cast<int>(i), 8));
  }
}

// Tiles of 97 over Bergen at 500 m left a last tile one pixel wide, which GDAL's netCDF
// driver refuses ("1-pixel width/height files not supported"): the grid is split evenly.
TEST(MakeLandMask, NoTileIsTooThinToRead) {
  const auto region = chart_make::parse_region("4.8/5.4/60.2/60.5");
  const auto grid = chart_make::plan_utm_grid(region, 500);
  chart_make::MaskOptions tiled;
  tiled.jobs = 2;
  tiled.tile_pixels = 97;
  EXPECT_EQ(chart_make::make_land_mask(region, grid, tiled).land,
            chart_make::make_land_mask(region, grid).land);
}

// Before, a region across the antimeridian was refused; the fine mask's lat/lon box must be
// one interval across 180 (PROJ's longitudes jump from 180 to -180 there).
TEST(MakeLandMask, TaveuniAcrossTheAntimeridianIsOneIslandOnBothSides) {
  usv::testing::TempDir dir;
  const auto region = chart_make::parse_region("179.7/-179.7/-17.1/-16.6");
  const auto grid = chart_make::plan_utm_grid(region, 200);
  const auto mask = chart_make::make_land_mask(region, grid);
  // The grid's easting of the 180th meridian at the island's latitude.
  const geo::UtmProjection utm(grid.epsg);
  std::vector<double> x{180.0}, y{-16.85};
  utm.to_utm(x, y);
  const int col_180 = static_cast<int>((x[0] - grid.x_min_m) / grid.cell_m);
  const int row = grid.height - 1 - static_cast<int>((y[0] - grid.y_min_m) / grid.cell_m);
  ASSERT_GT(col_180, 10);
  ASSERT_LT(col_180, grid.width - 10);
  // Taveuni's spine runs across 180° at about 16.85°S: land 1 km either side of it.
  const auto land = [&](int col) { return mask.land[static_cast<std::size_t>(row) * grid.width + col]; };
  EXPECT_EQ(land(col_180 - 5), 1);
  EXPECT_EQ(land(col_180 + 5), 1);
  EXPECT_GT(mask.land_share(), 0.1);
  EXPECT_LT(mask.land_share(), 0.4);
  const auto yaml = dir.path() / "taveuni.yaml";
  chart_make::write_chart(mask, yaml, "usv chart make --region 179.7/-179.7/-17.1/-16.6 --cell 200 -o taveuni.yaml");
  const auto info = chart_io::format_chart_info(chart_io::describe_chart(yaml));
  EXPECT_NE(info.find("179.7°E to 179.7°W"), std::string::npos) << info;
}

// std::filesystem::temp_directory_path threw filesystem_error for a TMPDIR that is no folder
// (a file, a name over NAME_MAX): `usv chart make` said neither where nor which variable.
TEST(MakeLandMask, ATmpdirThatIsNoFolderIsAnErrorNamingIt) {
  usv::testing::TempDir dir;
  const char* before = std::getenv("TMPDIR");
  const std::string kept = before ? before : "";
  const auto grid = chart_make::plan_utm_grid(kZhoushan, 102);
  for (const std::string& tmpdir :
       {dir.write("notes.txt", "not a folder").string(), dir.file(std::string(300, 't'))}) {
    setenv("TMPDIR", tmpdir.c_str(), 1);
    const auto e = error_of<chart_make::ChartMakeError>([&] { chart_make::make_land_mask(kZhoushan, grid); });
    EXPECT_EQ(e.rfind("no folder for GMT's temporary files: TMPDIR=" + tmpdir + ": ", 0), 0u) << e;
  }
  if (before) {
    setenv("TMPDIR", kept.c_str(), 1);
  } else {
    unsetenv("TMPDIR");
  }
}

// One GMT run failing among several (here a gmt on PATH that fails for the third tile, as a
// missing GSHHG file would): the error carries what GMT said, the runs still going are
// stopped, and no temporary folder is left.
TEST(MakeLandMask, AFailedTileIsAnErrorWithGmtsWordsAndLeavesNothingBehind) {
  usv::testing::TempDir dir;
  const auto real_gmt = process::find_on_path("gmt");
  ASSERT_FALSE(real_gmt.empty());
  const auto bin = dir.path() / "bin";
  std::filesystem::create_directories(bin);
  const auto fake = dir.write(
      "bin/gmt",
      "#!/bin/sh\ncase \"$*\" in *tile_2/*) echo 'grdlandmask: cannot find GSHHG file' >&2; "
      "exit 1;; esac\nexec " +
          real_gmt.string() + " \"$@\"\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  const auto tmp = dir.path() / "tmp";
  std::filesystem::create_directories(tmp);
  const std::string path_before = std::getenv("PATH");
  const char* tmp_before = std::getenv("TMPDIR");
  const std::string tmp_kept = tmp_before ? tmp_before : "";
  setenv("PATH", (bin.string() + ":" + path_before).c_str(), 1);
  setenv("TMPDIR", tmp.c_str(), 1);
  chart_make::MaskOptions tiled;
  tiled.jobs = 2;
  tiled.tile_pixels = 97;
  const auto e = error_of<chart_make::ChartMakeError>([&] {
    chart_make::make_land_mask(kZhoushan, chart_make::plan_utm_grid(kZhoushan, 102), tiled);
  });
  setenv("PATH", path_before.c_str(), 1);
  tmp_before ? setenv("TMPDIR", tmp_kept.c_str(), 1) : unsetenv("TMPDIR");
  EXPECT_EQ(e.rfind("gmt grdlandmask failed (is gmt-gshhg-full installed?): grdlandmask: cannot "
                    "find GSHHG file",
                    0),
            0u)
      << e;
  EXPECT_TRUE(std::filesystem::is_empty(tmp));
}

TEST(WriteChart, RefusesAnOutputThatIsNotYaml) {
  chart_make::LandMask mask;
  mask.grid.width = mask.grid.height = 2;
  mask.land.assign(4, 0);
  EXPECT_NE(error_of([&] { chart_make::write_chart(mask, "/tmp/chart.png", ""); }).find("expected NAME.yaml"),
            std::string::npos);
}
