#include <gtest/gtest.h>

#include "support/error_of.hpp"
#include "support/temp_dir.hpp"
#include <cstdio>
#include <vector>

#include "usv/chart_io/chart_loader.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/scenario/episode_source.hpp"
#include "usv/scenario/scenario.hpp"

using namespace usv;

namespace {
// The shipped chart: UTM zone 51N (EPSG:32651), western edge at easting 413,610 m, southern edge
// at northing 3,298,782 m, 172 x 84 cells of 102 m.
const std::string kChart = std::string(USV_SOURCE_DIR) + "/config/charts/zhoushan.yaml";
// The degree grid it was remade from: 122.106833-122.286833 E, 29.817667-29.893333 N in
// 170 x 82 cells, equal steps of latitude and longitude, so positions can be worked out by hand.
const std::string kDegreeChart = std::string(USV_SOURCE_DIR) + "/config/charts/degree/zhoushan.yaml";

using usv::testing::error_of;

scenario::Scenario load(const usv::testing::TempDir& dir, const std::string& text,
                        const std::string& chart = kChart) {
  return scenario::load_scenario(dir.write("s.yaml", "chart: " + chart + "\n" + text));
}

// "{lat: .., lon: ..}" of a point of the shipped UTM chart, `east` and `north` metres from
// its south-west corner, projected back by PROJ.
std::string utm_lat_lon(double east, double north) {
  std::vector<double> x{413610.0 + east}, y{3298782.0 + north};
  geo::UtmProjection(32651).to_lon_lat(x, y);
  char buf[80];
  std::snprintf(buf, sizeof buf, "{lat: %.9f, lon: %.9f}", y[0], x[0]);
  return buf;
}

core::Cell first_land(const core::Grid& g) {
  for (int i = 0;; ++i) {
    if (!g.is_water(g.cell_at(i))) return g.cell_at(i);
  }
}
}  // namespace

TEST(Scenario, ReadsEveryBlock) {
  usv::testing::TempDir dir;
  const auto s = load(dir, "episodes: 3\nseed: 9\nstep_limit: 50\nradar: {range_m: 204}\n"
                           "reward: {closer: 1}\nstart_goal: {mode: random, min_separation_m: 800}\n");
  EXPECT_EQ(s.episodes, 3);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.episode.step_limit, 50);
  EXPECT_DOUBLE_EQ(s.episode.radar.range_m, 204.0);
  EXPECT_DOUBLE_EQ(s.episode.reward.closer, 1.0);
  EXPECT_DOUBLE_EQ(s.episode.reward.not_closer, -7.0);
  EXPECT_DOUBLE_EQ(s.start_goal.sampling.min_separation_m, 800.0);
}

TEST(Scenario, NamesAWronglyTypedKey) {
  usv::testing::TempDir dir;
  const auto err = error_of([&] { load(dir, "step_limit: many\n"); });
  EXPECT_NE(err.find("s.yaml: step_limit: expected an integer"), std::string::npos) << err;
}

TEST(Scenario, NamesAnUnknownKeyAndListsTheKnownOnes) {
  usv::testing::TempDir dir;
  const auto err = error_of([&] { load(dir, "radar: {rnage_m: 3}\n"); });
  EXPECT_NE(err.find("radar.rnage_m: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("range_m"), std::string::npos) << err;
}

TEST(Scenario, RejectsNonPositiveStepLimitsAndEpisodes) {
  usv::testing::TempDir dir;
  EXPECT_NE(error_of([&] { load(dir, "step_limit: 0\n"); }).find("step_limit: must be a positive"), std::string::npos);
  EXPECT_NE(error_of([&] { load(dir, "episodes: -1\n"); }).find("episodes"), std::string::npos);
}

TEST(Scenario, ReadsAListOfChartsRelativeToTheFile) {
  usv::testing::TempDir dir;
  const auto s = scenario::load_scenario(
      dir.write("s.yaml", "charts: [a.yaml, " + kChart + "]\n"));
  ASSERT_EQ(s.chart_paths.size(), 2u);
  EXPECT_EQ(s.chart_paths[0], dir.path() / "a.yaml");
  EXPECT_EQ(s.chart_paths[1], std::filesystem::path(kChart));
  EXPECT_EQ(s.chart_path, s.chart_paths[0]);
  const auto one = load(dir, "");
  ASSERT_EQ(one.chart_paths.size(), 1u);
  EXPECT_EQ(one.chart_paths[0], std::filesystem::path(kChart));
}

TEST(Scenario, WantsExactlyOneOfChartAndCharts) {
  usv::testing::TempDir dir;
  const auto both = error_of([&] { load(dir, "charts: [" + kChart + "]\n"); });
  EXPECT_NE(both.find("s.yaml: charts: give exactly one of chart"), std::string::npos) << both;
  const auto neither = error_of([&] { scenario::load_scenario(dir.write("n.yaml", "episodes: 2\n")); });
  EXPECT_NE(neither.find("n.yaml: chart: give exactly one of chart"), std::string::npos) << neither;
  const auto empty = error_of([&] { scenario::load_scenario(dir.write("e.yaml", "charts: []\n")); });
  EXPECT_NE(empty.find("e.yaml: charts: expected a non-empty list"), std::string::npos) << empty;
  const auto scalar = error_of([&] { scenario::load_scenario(dir.write("t.yaml", "charts: a.yaml\n")); });
  EXPECT_NE(scalar.find("t.yaml: charts: expected"), std::string::npos) << scalar;
}

TEST(EpisodeSource, RejectsAFixedStartOnLand) {
  usv::testing::TempDir dir;
  const auto chart = chart_io::load_chart(kChart);
  const auto land = first_land(chart.grid);
  const auto s = load(dir, "start_goal: {mode: fixed, pairs: [{start: [" + std::to_string(land.x) + ", " +
                               std::to_string(land.y) + "], goal: [60, 20]}]}\n");
  const auto err = error_of([&] { scenario::EpisodeSource(chart.grid, s.episode, s.start_goal, 1); });
  EXPECT_NE(err.find("start"), std::string::npos) << err;
  EXPECT_NE(err.find("on land"), std::string::npos) << err;
}

TEST(EpisodeSource, RejectsAFixedGoalOffTheChart) {
  usv::testing::TempDir dir;
  const auto chart = chart_io::load_chart(kChart);
  const auto s = load(dir, "start_goal: {mode: fixed, pairs: [{start: [60, 20], goal: [500, 20]}]}\n");
  const auto err = error_of([&] { scenario::EpisodeSource(chart.grid, s.episode, s.start_goal, 1); });
  EXPECT_NE(err.find("goal (500, 20) is off the chart"), std::string::npos) << err;
}

TEST(EpisodeSource, RejectsAPairWithNoWaterPathBetween) {
  // Two basins split by a wall of land.
  std::vector<std::int8_t> occ(6 * 2, 0);
  occ[2] = occ[8] = 100;
  const core::Grid g(6, 2, 10.0, occ);
  scenario::StartGoalConfig sg;
  sg.mode = scenario::StartGoalMode::kFixed;
  sg.pairs = {{{0, 0}, {5, 1}}};
  const auto err = error_of([&] { scenario::EpisodeSource(g, {}, sg, 1); });
  EXPECT_NE(err.find("no water path"), std::string::npos) << err;
}

TEST(EpisodeSource, GivesEachEpisodeItsOwnReproduciblePair) {
  const auto chart = chart_io::load_chart(kChart);
  scenario::StartGoalConfig sg;
  const scenario::EpisodeSource a(chart.grid, {}, sg, 5), b(chart.grid, {}, sg, 5);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(a.episode(i).start, b.episode(i).start);
    EXPECT_EQ(a.episode(i).goal, b.episode(i).goal);
    EXPECT_TRUE(a.components().connected(a.episode(i).start, a.episode(i).goal));
  }
  EXPECT_FALSE(a.episode(0).start == a.episode(1).start && a.episode(0).goal == a.episode(1).goal);
}

TEST(Scenario, ReadsTheKnowledgeBlockAndDefaultsToKnown) {
  usv::testing::TempDir dir;
  EXPECT_EQ(load(dir, "").knowledge.mode, knowledge::KnowledgeMode::kKnown);
  const auto s = load(dir, "knowledge: {mode: partial, seed: 7, uncharted_rocks: 10, coastline_shift_cells: -1}\n");
  EXPECT_EQ(s.knowledge.mode, knowledge::KnowledgeMode::kPartial);
  EXPECT_EQ(s.knowledge.seed, 7u);
  EXPECT_EQ(s.knowledge.perturbations.uncharted_rocks, 10);
  EXPECT_EQ(s.knowledge.perturbations.coastline_shift_cells, -1);
}

TEST(Scenario, NamesABadKnowledgeKeyAndValue) {
  usv::testing::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"knowledge: {mode: oracle}\n", "s.yaml: knowledge.mode: expected known, partial or unknown, got \"oracle\""},
      {"knowledge: {mode: partial, rocks: 3}\n", "s.yaml: knowledge.rocks: unknown key (known keys: mode, seed,"},
      {"knowledge: {mode: partial, phantom_land: -2}\n", "s.yaml: knowledge.phantom_land: expected an integer >= 0, got -2"},
      {"knowledge: {unknown_regions: 2}\n", "s.yaml: knowledge.unknown_regions: is a perturbation setting, used only with mode: partial"},
      {"knowledge: partial\n", "s.yaml: knowledge: expected a mapping"},
  };
  for (const auto& [text, expected] : cases) {
    // C++17 cannot capture a structured binding (clang refuses; C++20 allows it): by name.
    const auto err = error_of([&, &text = text] { load(dir, text); });
    EXPECT_NE(err.find(expected), std::string::npos) << text << " -> " << err;
  }
}

TEST(Scenario, TakesAFixedStartOrGoalInLatLonOnADegreeGrid) {
  usv::testing::TempDir dir;
  const auto s = load(dir,
                      "start_goal: {mode: fixed, pairs: [{start: {lat: 29.8181, lon: 122.1072}, "
                      "goal: [150, 70]}]}\n",
                      kDegreeChart);
  ASSERT_EQ(s.start_goal.pairs.size(), 1u);
  EXPECT_EQ(s.start_goal.pairs[0].start, (core::Cell{0, 0}));  // the south-west cell
  EXPECT_EQ(s.start_goal.pairs[0].goal, (core::Cell{150, 70}));
  const auto ne = load(dir, "start_goal: {mode: fixed, pairs: [{start: [1, 1], goal: {lat: 29.8931, lon: 122.2866}}]}\n",
                       kDegreeChart);
  EXPECT_EQ(ne.start_goal.pairs[0].goal, (core::Cell{169, 81}));
}

TEST(Scenario, TakesAFixedStartOrGoalInLatLonOnAUtmChart) {
  usv::testing::TempDir dir;
  // 20 m inside the south-west corner, and the centre of cell (150, 70).
  const auto s = load(dir, "start_goal: {mode: fixed, pairs: [{start: " + utm_lat_lon(20, 20) +
                               ", goal: " + utm_lat_lon(150.5 * 102, 70.5 * 102) + "}]}\n");
  ASSERT_EQ(s.start_goal.pairs.size(), 1u);
  EXPECT_EQ(s.start_goal.pairs[0].start, (core::Cell{0, 0}));
  EXPECT_EQ(s.start_goal.pairs[0].goal, (core::Cell{150, 70}));
  const auto ne = load(dir, "start_goal: {mode: fixed, pairs: [{start: [1, 1], goal: " +
                                utm_lat_lon(172 * 102 - 20, 84 * 102 - 20) + "}]}\n");
  EXPECT_EQ(ne.start_goal.pairs[0].goal, (core::Cell{171, 83}));  // the north-east cell
}

TEST(Scenario, NamesALatLonPositionOffTheChartOrOnAChartWithoutGeo) {
  usv::testing::TempDir dir;
  const auto off = error_of([&] {
    load(dir, "start_goal: {mode: fixed, pairs: [{start: {lat: 30.5, lon: 122.2}, goal: [150, 70]}]}\n");
  });
  EXPECT_NE(off.find("start_goal.pairs[0].start: position 30.500000, 122.200000 (lat, lon) is off the chart"),
            std::string::npos)
      << off;
  EXPECT_NE(error_of([&] {
              load(dir, "start_goal: {mode: fixed, pairs: [{start: {lat: 29.85}, goal: [150, 70]}]}\n");
            }).find("start_goal.pairs[0].start.lon: missing required key"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load(dir, "start_goal: {mode: fixed, pairs: [{start: \"here\", goal: [150, 70]}]}\n");
            }).find("expected a cell [x, y] or a position {lat: .., lon: ..}"),
            std::string::npos);
  dir.write("nogeo.yaml", "image: " + std::string(USV_SOURCE_DIR) +
                              "/config/charts/zhoushan.png\nresolution: 102\norigin: [0, 0, 0]\nnegate: 0\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto nogeo = error_of([&] {
    scenario::load_scenario(dir.write(
        "g.yaml", "chart: nogeo.yaml\nstart_goal: {mode: fixed, pairs: [{start: {lat: 29.85, lon: 122.2}, goal: [1, 1]}]}\n"));
  });
  EXPECT_NE(nogeo.find("start_goal.pairs[0].start: "), std::string::npos) << nogeo;
  EXPECT_NE(nogeo.find("has no geo block"), std::string::npos) << nogeo;
}

namespace {
// Cells 100..109 x 40..44 of zhoushan (102 m cells): as a rectangle in chart-frame metres
// and in lat/lon: on the degree grid 0.18° / 170 cells of longitude, 0.075666° / 82 cells of
// latitude; on the UTM chart the rectangle's corners projected back by PROJ.
const char* kZoneMetres =
    "no_go_zones:\n  - {name: anchorage, polygon: [[10200, 4080], [11220, 4080], [11220, 4590], "
    "[10200, 4590]]}\n";
std::string zone_lat_lon() {
  const double w = 122.106833, s = 29.817667, dx = (122.286833 - w) / 170,
               dy = (29.893333 - s) / 82;
  auto v = [&](int x, int y) {
    return "{lat: " + std::to_string(s + y * dy) + ", lon: " + std::to_string(w + x * dx) + "}";
  };
  return "no_go_zones:\n  - polygon: [" + v(100, 40) + ", " + v(110, 40) + ", " + v(110, 45) +
         ", " + v(100, 45) + "]\n";
}
std::string zone_lat_lon_utm() {
  return "no_go_zones:\n  - polygon: [" + utm_lat_lon(10200, 4080) + ", " + utm_lat_lon(11220, 4080) + ", " +
         utm_lat_lon(11220, 4590) + ", " + utm_lat_lon(10200, 4590) + "]\n";
}
}  // namespace

TEST(NoGoZones, BurnEveryCellWhoseCentreIsInsideAndNoOther) {
  usv::testing::TempDir dir;
  const auto s = load(dir, kZoneMetres);
  ASSERT_EQ(s.no_go_zones.size(), 1u);
  EXPECT_EQ(s.no_go_zones[0].key, "no_go_zones[0] (anchorage)");
  const auto chart = chart_io::load_chart(kChart);
  const auto burnt = scenario::burn_no_go_zones(chart.grid, s.no_go_zones, kChart, s.file);
  int inside_water = 0;
  for (int i = 0; i < chart.grid.width() * chart.grid.height(); ++i) {
    const auto c = chart.grid.cell_at(i);
    const bool inside = c.x >= 100 && c.x <= 109 && c.y >= 40 && c.y <= 44;
    if (inside) {
      EXPECT_FALSE(burnt.is_water(c)) << to_string(c);
      inside_water += chart.grid.is_water(c);
    } else {
      EXPECT_EQ(burnt.value(c), chart.grid.value(c)) << to_string(c);
    }
  }
  EXPECT_GT(inside_water, 10);  // the zone lies over water, so the test sees it burn
  EXPECT_EQ(burnt.water_cell_count(), chart.grid.water_cell_count() - inside_water);
}

TEST(NoGoZones, InLatLonBurnTheSameCellsAsInMetresOnADegreeGrid) {
  usv::testing::TempDir dir;
  const auto chart = chart_io::load_chart(kDegreeChart);
  const auto metres = load(dir, kZoneMetres, kDegreeChart);
  const auto lat_lon = load(dir, zone_lat_lon(), kDegreeChart);
  EXPECT_TRUE(lat_lon.no_go_zones[0].lat_lon);
  EXPECT_EQ(scenario::burn_no_go_zones(chart.grid, lat_lon.no_go_zones, kDegreeChart, "").occupancy(),
            scenario::burn_no_go_zones(chart.grid, metres.no_go_zones, kDegreeChart, "").occupancy());
}

TEST(NoGoZones, InLatLonBurnTheSameCellsAsInMetresOnAUtmChart) {
  usv::testing::TempDir dir;
  const auto chart = chart_io::load_chart(kChart);
  const auto metres = load(dir, kZoneMetres);
  const auto lat_lon = load(dir, zone_lat_lon_utm());
  EXPECT_TRUE(lat_lon.no_go_zones[0].lat_lon);
  const auto burnt = scenario::burn_no_go_zones(chart.grid, lat_lon.no_go_zones, kChart, "");
  EXPECT_EQ(burnt.occupancy(), scenario::burn_no_go_zones(chart.grid, metres.no_go_zones, kChart, "").occupancy());
  EXPECT_LT(burnt.water_cell_count(), chart.grid.water_cell_count());  // it burnt something
}

// A vertex far beyond any chart is finite, but its cell index is beyond int: the conversion
// was undefined behaviour (UBSan: float-cast-overflow). Now it is a zone off the chart, and a
// ConfigError like every other bad setting.
TEST(NoGoZones, AVertexFarBeyondTheChartIsAZoneOffTheChart) {
  usv::testing::TempDir dir;
  try {
    load(dir, "no_go_zones: [{polygon: [[1e300, 1e300], [2e300, 1e300], [2e300, 2e300]]}]\n");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_go_zones[0]: the polygon holds no cell centre"),
              std::string::npos)
        << e.what();
  }
}

// The radar window against the chart it runs on: the file, the key and the chart are named.
TEST(Scenario, ARadarWiderThanAnyChartOnItsCellsIsAnErrorNamingTheFileAndTheChart) {
  usv::testing::TempDir dir;
  const auto sc = load(dir, "radar: {range_m: 1e9}\n");
  const auto far = error_of([&] { scenario::check_radar_on_chart(sc, 102.0, "c.yaml"); });
  EXPECT_NE(
      far.find("s.yaml: radar.range_m: 1e+09 m is 9.80392e+06 cells of 102 m; a radar sees at most "
               "4096 cells each way (chart c.yaml)"),
      std::string::npos)
      << far;
  const auto short_radar = load(dir, "radar: {range_m: 100}\n");
  EXPECT_NE(scenario::check_radar_on_chart(short_radar, 250.0, "c.yaml").find("any neighbour"),
            std::string::npos);
  EXPECT_EQ(scenario::check_radar_on_chart(load(dir, ""), 102.0, "c.yaml"), "");
}

// Zones over the whole chart left no water, and the error came from make_world, naming no zone.
TEST(NoGoZones, ZonesThatCoverEveryWaterCellAreAnErrorNamingThem) {
  usv::testing::TempDir dir;
  const auto all = error_of([&] {
    load(dir, "no_go_zones: [{polygon: [[-1e6, -1e6], [1e6, -1e6], [1e6, 1e6], [-1e6, 1e6]]}]\n");
  });
  EXPECT_NE(all.find("s.yaml: no_go_zones: the zones cover every water cell of the chart"),
            std::string::npos)
      << all;
  // Vertices at 1e300 m overflowed the point-in-polygon test in doubles: it held no cell centre.
  const auto far = error_of(
      [&] { load(dir, "no_go_zones: [{polygon: [[1e300, 0], [0, 1e300], [-1e300, -1e300]]}]\n"); });
  EXPECT_NE(far.find("the zones cover every water cell"), std::string::npos) << far;
}

TEST(NoGoZones, NameAShortPolygonAZoneOffTheChartAndLatLonWithoutGeo) {
  usv::testing::TempDir dir;
  const auto short_zone =
      error_of([&] { load(dir, "no_go_zones: [{polygon: [[0, 0], [100, 0]]}]\n"); });
  EXPECT_NE(short_zone.find("no_go_zones[0].polygon: a zone needs at least 3 vertices, got 2"),
            std::string::npos)
      << short_zone;
  const auto off = error_of([&] {
    load(dir,
         "no_go_zones: [{name: far, polygon: [[-5000, -5000], [-4000, -5000], [-4000, -4000]]}]\n");
  });
  EXPECT_NE(off.find("no_go_zones[0] (far): the polygon holds no cell centre of the chart"),
            std::string::npos)
      << off;
  EXPECT_NE(off.find("off the chart or thinner than a cell"), std::string::npos) << off;
  const auto mixed = error_of([&] {
    load(dir, "no_go_zones: [{polygon: [[0, 0], {lat: 29.85, lon: 122.2}, [100, 100]]}]\n");
  });
  EXPECT_NE(mixed.find("no_go_zones[0].polygon[1]: mixes {lat, lon} and [x, y] metres"),
            std::string::npos)
      << mixed;
  EXPECT_NE(error_of([&] {
              load(dir, "no_go_zones: [{polygon: [[0, 0], [1, 2, 3], [100, 100]]}]\n");
            }).find("expected [x, y] in metres, got 3 numbers"),
            std::string::npos);
  dir.write("nogeo.yaml",
            "image: " + std::string(USV_SOURCE_DIR) +
                "/config/charts/zhoushan.png\nresolution: 102\norigin: [0, 0, 0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto nogeo = error_of([&] {
    scenario::load_scenario(dir.write("g.yaml", "chart: nogeo.yaml\n" + zone_lat_lon()));
  });
  EXPECT_NE(nogeo.find("g.yaml: no_go_zones[0]: a polygon in lat/lon needs a geo chart"),
            std::string::npos)
      << nogeo;
  EXPECT_NE(nogeo.find("has no geo block"), std::string::npos) << nogeo;
}
