#include "usv/archipelago/archipelago.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "usv/core/components.hpp"
#include "usv/core/rng.hpp"
#include "usv/planning/grid_search.hpp"

using namespace usv;
using archipelago::ArchipelagoConfig;
using archipelago::make_archipelago;

namespace {

bool land(const core::Grid& g, int x, int y) { return g.in_bounds({x, y}) && !g.is_water({x, y}); }

double land_share(const core::Grid& g) {
  return 1.0 - static_cast<double>(g.water_cell_count()) / (g.width() * g.height());
}

// Land cells with no land among their 8 neighbours: rocks.
int single_cell_islands(const core::Grid& g) {
  int n = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!land(g, x, y)) continue;
      bool alone = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx || dy) && land(g, x + dx, y + dy)) alone = false;
        }
      }
      n += alone;
    }
  }
  return n;
}

// Water cells one cell wide between land on both sides (west and east, or south and
// north) whose neighbours along the passage are water too: the inside of a narrow channel.
int narrow_passage_cells(const core::Grid& g) {
  int n = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!g.is_water({x, y})) continue;
      const bool ew = land(g, x - 1, y) && land(g, x + 1, y) && g.is_water({x, y - 1}) && g.is_water({x, y + 1});
      const bool ns = land(g, x, y - 1) && land(g, x, y + 1) && g.is_water({x - 1, y}) && g.is_water({x + 1, y});
      n += ew || ns;
    }
  }
  return n;
}

// Water cells with land within `reach` cells in exactly three of the four directions and
// none in the fourth: the inside of a U-shaped bay (or a dead-end inlet).
int dead_end_cells(const core::Grid& g, int reach) {
  int n = 0;
  const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!g.is_water({x, y})) continue;
      int closed = 0;
      for (const auto& d : dirs) {
        for (int k = 1; k <= reach; ++k) {
          const core::Cell c{x + k * d[0], y + k * d[1]};
          if (!g.in_bounds(c)) break;
          if (!g.is_water(c)) {
            ++closed;
            break;
          }
        }
      }
      n += closed == 3;
    }
  }
  return n;
}

std::size_t largest_component(const core::Grid& g) {
  const core::WaterComponents c(g, core::MotionRules{});
  std::size_t best = 0;
  for (int id = 0; id < c.count(); ++id) best = std::max(best, c.members(id).size());
  return best;
}

// FNV-1a over the occupancy bytes.
std::uint64_t digest(const core::Grid& g) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::int8_t v : g.occupancy()) {
    h ^= static_cast<std::uint8_t>(v);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string error_of(const ArchipelagoConfig& c) {
  try {
    make_archipelago(c, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The error names the field and the value (or the limit it broke).
void expect_named(const ArchipelagoConfig& c, const std::string& field, const std::string& value) {
  const std::string message = error_of(c);
  EXPECT_NE(message.find(field), std::string::npos) << message;
  EXPECT_NE(message.find(value), std::string::npos) << message;
}

}  // namespace

TEST(Archipelago, SameConfigAndSeedGiveTheSameGridByteForByte) {
  const ArchipelagoConfig c;
  const auto a = make_archipelago(c, 42);
  const auto b = make_archipelago(c, 42);
  EXPECT_EQ(a.occupancy(), b.occupancy());
  EXPECT_EQ(a.width(), 140);
  EXPECT_EQ(a.height(), 110);
  EXPECT_DOUBLE_EQ(a.resolution(), 250.0);
}

TEST(Archipelago, IsTheSameChartOnEveryBuildAndStandardLibrary) {
  // Pinned: a change here means every seed now names another chart (retrain, re-evaluate).
  EXPECT_EQ(digest(make_archipelago(ArchipelagoConfig{}, 1)), 0xe3775cb24bc3f8b1ULL);
}

TEST(Archipelago, DifferentSeedsGiveDifferentCharts) {
  const ArchipelagoConfig c;
  EXPECT_NE(make_archipelago(c, 1).occupancy(), make_archipelago(c, 2).occupancy());
  EXPECT_NE(make_archipelago(c, 2).occupancy(), make_archipelago(c, 3).occupancy());
}

TEST(Archipelago, HoldsTheTargetShareOfLand) {
  for (double share : {0.1, 0.3, 0.5, 0.7}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      ArchipelagoConfig c;
      c.land_share = share;
      archipelago::ArchipelagoStats stats;
      const auto g = make_archipelago(c, seed, &stats);
      EXPECT_NEAR(land_share(g), share, 0.05) << "share " << share << " seed " << seed;
      EXPECT_DOUBLE_EQ(stats.land_share, land_share(g));
    }
  }
}

TEST(Archipelago, AllWaterIsOneNavigableBody) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    ArchipelagoConfig c;
    c.land_share = seed % 2 ? 0.3 : 0.5;
    c.land_border = seed % 3 == 0;
    const auto g = make_archipelago(c, seed);
    EXPECT_EQ(largest_component(g), static_cast<std::size_t>(g.water_cell_count())) << "seed " << seed;
  }
}

// Small islands on a large chart cut off hundreds of water bodies: joining stopped after 64 of
// them and left 368 bodies (300 x 300 cells, islands of 4, half land); the rest are now filled.
TEST(Archipelago, AllWaterIsOneBodyWhenMoreBodiesAreCutOffThanAreJoined) {
  ArchipelagoConfig c;
  c.width = c.height = 300;
  c.feature_cells = 4;
  c.land_share = 0.5;
  archipelago::ArchipelagoStats stats;
  const auto g = make_archipelago(c, 1, &stats);
  EXPECT_EQ(stats.joined_pockets, 64);
  EXPECT_GT(stats.filled_pockets, 0);
  EXPECT_EQ(largest_component(g), static_cast<std::size_t>(g.water_cell_count()));
}

TEST(Archipelago, EmptyChartIsAllWaterWithOnlyItsRocks) {
  ArchipelagoConfig c;
  c.land_share = 0.0;
  c.channels = 0;
  c.bays = 0;
  c.rocks = 7;
  const auto g = make_archipelago(c, 3);
  EXPECT_EQ(g.width() * g.height() - g.water_cell_count(), 7);
  EXPECT_EQ(single_cell_islands(g), 7);
}

TEST(Archipelago, PlacesTheRocksAsSingleCellIslands) {
  ArchipelagoConfig c;
  c.rocks = 0;
  archipelago::ArchipelagoStats stats;
  const auto without = make_archipelago(c, 5);
  c.rocks = 30;
  const auto with = make_archipelago(c, 5, &stats);
  EXPECT_EQ(stats.rocks, 30);
  EXPECT_GE(single_cell_islands(with), single_cell_islands(without) + 25);
}

TEST(Archipelago, CarvesNarrowChannelsThroughLand) {
  ArchipelagoConfig c;
  c.land_share = 0.4;
  c.channels = 0;
  int without = 0, with = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    c.channels = 0;
    without += narrow_passage_cells(make_archipelago(c, seed));
    c.channels = 5;
    archipelago::ArchipelagoStats stats;
    with += narrow_passage_cells(make_archipelago(c, seed, &stats));
    EXPECT_EQ(stats.channels, 5) << "seed " << seed;
  }
  EXPECT_GE(with, without + 4 * 5 * 2);  // five cuts of at least 3 cells a chart, most 1 wide
}

TEST(Archipelago, PlacesUShapedBaysThatAreDeadEnds) {
  ArchipelagoConfig c;
  int without = 0, with = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    c.bays = 0;
    without += dead_end_cells(make_archipelago(c, seed), 16);
    c.bays = 6;
    archipelago::ArchipelagoStats stats;
    with += dead_end_cells(make_archipelago(c, seed, &stats), 16);
    EXPECT_EQ(stats.bays, 6) << "seed " << seed;
  }
  EXPECT_GE(with, without + 4 * 6 * 6);  // each bay's inlet is at least 3 x 4 cells
}

TEST(Archipelago, LandBorderPutsAMainlandAlongOneEdge) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    ArchipelagoConfig c;
    c.land_border = true;
    const auto g = make_archipelago(c, seed);
    int best = 0;
    int west = 0, east = 0, south = 0, north = 0;
    for (int y = 0; y < g.height(); ++y) west += land(g, 0, y), east += land(g, g.width() - 1, y);
    for (int x = 0; x < g.width(); ++x) south += land(g, x, 0), north += land(g, x, g.height() - 1);
    best = std::max({west * 100 / g.height(), east * 100 / g.height(), south * 100 / g.width(),
                     north * 100 / g.width()});
    EXPECT_GE(best, 90) << "seed " << seed;
  }
}

TEST(Archipelago, AStarFindsRoutesBetweenRandomWaterCells) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    ArchipelagoConfig c;
    c.land_border = seed == 2;
    const auto g = make_archipelago(c, seed);
    std::vector<int> water;
    for (int i = 0; i < g.width() * g.height(); ++i) {
      if (g.is_water(g.cell_at(i))) water.push_back(i);
    }
    core::Rng rng(seed);
    for (int k = 0; k < 20; ++k) {
      const auto a = g.cell_at(water[rng.uniform_int(water.size())]);
      const auto b = g.cell_at(water[rng.uniform_int(water.size())]);
      const auto route = planning::shortest_path(g, core::MotionRules{}, a, b, 1.0);
      ASSERT_TRUE(route.has_value()) << "seed " << seed << " from " << core::to_string(a) << " to "
                                     << core::to_string(b);
      EXPECT_GE(route->length_m + 1e-9, planning::octile_distance_m(a, b, g.resolution()));
      EXPECT_EQ(route->cells.front(), a);
      EXPECT_EQ(route->cells.back(), b);
    }
  }
}

TEST(Archipelago, RejectsBadConfigsNamingTheField) {
  ArchipelagoConfig c;
  c.width = 0;
  expect_named(c, "width", "0");
  c = {};
  c.height = -5;
  expect_named(c, "height", "-5");
  c = {};
  c.width = 2001;
  c.height = 2000;
  expect_named(c, "width", "4002000");
  c = {};
  c.resolution_m = 0.0;
  expect_named(c, "resolution_m", "0");
  c.resolution_m = 1e-300;  // written, and every radar window on it overflowed
  expect_named(c, "resolution_m", "from 0.001 to 1e+06");
  c = {};
  c.land_share = 0.85;
  expect_named(c, "land_share", "0.85");
  c = {};
  c.land_share = -0.1;
  expect_named(c, "land_share", "-0.1");
  c = {};
  c.feature_cells = 1.0;
  expect_named(c, "feature_cells", "1");
  c = {};
  c.channels = -1;
  expect_named(c, "channels", "-1");
  c = {};
  c.bays = -2;
  expect_named(c, "bays", "-2");
  c = {};
  c.rocks = -3;
  expect_named(c, "rocks", "-3");
}

// Each feature gets a fixed number of random attempts, so a huge count was a hang (100,000
// channels ran 51 s, 2e9 overflowed the attempt count), and an island wider than the chart
// made the generator run for minutes: both are refused, naming the key and the limit.
TEST(Archipelago, RefusesCountsAndIslandSizesThatWouldNotFinish) {
  ArchipelagoConfig c;
  c.channels = 2'000'000'000;
  expect_named(c, "channels", "2000000000");
  c = {};
  c.bays = 10'001;
  expect_named(c, "bays", "10001");
  c = {};
  c.rocks = 10'001;
  expect_named(c, "rocks", "0 to 10000");
  c = {};
  c.feature_cells = 1e6;
  expect_named(c, "feature_cells", "2 to 140 cells");
  c = {};
  c.feature_cells = 141.0;  // the default chart's longest side is 140
  expect_named(c, "feature_cells", "141");
  c = {};
  c.feature_cells = 140.0;
  c.rocks = 10'000;
  EXPECT_NO_THROW(archipelago::validate(c));
}

TEST(ArchipelagoConfigReader, ReadsEveryKeyAndKeepsDefaultsForTheRest) {
  const auto node = config::ConfigNode::load_string(
      "width: 80\nheight: 60\nresolution_m: 100\nland_share: 0.4\nfeature_cells: 9\n"
      "channels: 1\nbays: 2\nrocks: 0\nland_border: true\n",
      "test");
  const auto c = archipelago::read_archipelago_config(node);
  EXPECT_EQ(c.width, 80);
  EXPECT_EQ(c.height, 60);
  EXPECT_DOUBLE_EQ(c.resolution_m, 100.0);
  EXPECT_DOUBLE_EQ(c.land_share, 0.4);
  EXPECT_DOUBLE_EQ(c.feature_cells, 9.0);
  EXPECT_EQ(c.channels, 1);
  EXPECT_EQ(c.bays, 2);
  EXPECT_EQ(c.rocks, 0);
  EXPECT_TRUE(c.land_border);
  const auto defaults = archipelago::read_archipelago_config(config::ConfigNode::load_string("{}", "test"));
  EXPECT_EQ(defaults.width, ArchipelagoConfig{}.width);
  EXPECT_EQ(defaults.rocks, ArchipelagoConfig{}.rocks);
}

TEST(ArchipelagoConfigReader, NamesTheOriginKeyAndValueOfABadSetting) {
  const auto fails_with = [](const std::string& yaml, const std::string& key, const std::string& value) {
    try {
      archipelago::read_archipelago_config(config::ConfigNode::load_string(yaml, "gen.yaml"));
      ADD_FAILURE() << yaml << " was accepted";
    } catch (const config::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("gen.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find(value), std::string::npos) << m;
    }
  };
  fails_with("land_share: 0.9\n", "land_share", "0.9");
  fails_with("rocks: -4\n", "rocks", "-4");
  fails_with("width: wide\n", "width", "wide");
  fails_with("islands: 3\n", "islands", "islands");
}
