#include "usv/knowledge/knowledge.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "support/error_of.hpp"
#include "support/temp_dir.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/core/components.hpp"
#include "usv/knowledge/knowledge_config.hpp"
#include "usv/scenario/scenario.hpp"

using namespace usv;
using knowledge::KnowledgeConfig;
using knowledge::KnowledgeMode;

namespace {

std::shared_ptr<const core::Grid> load(const std::string& name) {
  return std::make_shared<const core::Grid>(
      chart_io::load_chart(std::string(USV_SOURCE_DIR) + "/config/charts/" + name + ".yaml").grid);
}

const std::shared_ptr<const core::Grid>& kornati() {
  static const auto g = load("kornati");
  return g;
}

std::shared_ptr<const core::Grid> water_grid(int w, int h) {
  return std::make_shared<const core::Grid>(w, h, 10.0,
                                            std::vector<std::int8_t>(w * h, core::kFree));
}

// A water grid with land at the given cells.
std::shared_ptr<const core::Grid> grid_with_land(int w, int h,
                                                 const std::vector<core::Cell>& land) {
  std::vector<std::int8_t> occ(w * h, core::kFree);
  for (const auto& c : land) occ[c.y * w + c.x] = core::kOccupied;
  return std::make_shared<const core::Grid>(w, h, 10.0, occ);
}

std::vector<core::Cell> block(int x0, int y0, int w, int h) {
  std::vector<core::Cell> out;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) out.push_back({x, y});
  return out;
}

KnowledgeConfig partial(std::uint64_t seed,
                        const std::function<void(knowledge::Perturbations&)>& set) {
  KnowledgeConfig c;
  c.mode = KnowledgeMode::kPartial;
  c.seed = seed;
  set(c.perturbations);
  return c;
}

KnowledgeConfig everything_on(std::uint64_t seed) {
  return partial(seed, [](auto& p) {
    p.phantom_land = 4;
    p.uncharted_islands = 3;
    p.uncharted_rocks = 10;
    p.coastline_shift_cells = 1;
    p.unknown_regions = 2;
  });
}

// Indices where two grids differ.
std::vector<int> changed(const core::Grid& a, const core::Grid& b) {
  std::vector<int> out;
  for (std::size_t i = 0; i < a.occupancy().size(); ++i) {
    if (a.occupancy()[i] != b.occupancy()[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

// 8-connected groups of a set of cells.
std::vector<std::vector<int>> groups(const core::Grid& g, const std::vector<int>& cells) {
  std::map<int, int> group;
  std::vector<std::vector<int>> out;
  for (const int start : cells) {
    if (group.count(start)) continue;
    out.emplace_back(std::vector<int>{start});
    group[start] = static_cast<int>(out.size()) - 1;
    for (std::size_t k = 0; k < out.back().size(); ++k) {
      const auto c = g.cell_at(out.back()[k]);
      for (const int n : cells) {
        const auto d = g.cell_at(n);
        if (!group.count(n) && std::abs(d.x - c.x) <= 1 && std::abs(d.y - c.y) <= 1) {
          group[n] = group[start];
          out.back().push_back(n);
        }
      }
    }
  }
  return out;
}

using usv::testing::error_of;

// Same water components, and any two cells connected on the chart still connected.
void expect_connectivity_kept(const core::Grid& chart, const core::Grid& truth,
                              bool corner_cutting) {
  const core::MotionRules rules{corner_cutting};
  const core::WaterComponents before(chart, rules), after(truth, rules);
  EXPECT_EQ(after.count(), before.count());
  std::map<int, int> image;
  for (int i = 0; i < truth.width() * truth.height(); ++i) {
    const auto c = truth.cell_at(i);
    if (!truth.is_water(c)) continue;
    const auto [it, fresh] = image.emplace(before.id(c), after.id(c));
    ASSERT_EQ(it->second, after.id(c))
        << "cell " << core::to_string(c) << " cut off from its chart component";
  }
}

}  // namespace

TEST(KnowledgeModes, KnownGivesTheChartAsTruthAndBelief) {
  const auto w = knowledge::make_world(kornati(), {});
  EXPECT_EQ(w.truth, kornati());
  EXPECT_EQ(w.believed, kornati());
}

TEST(KnowledgeModes, UnknownHidesEveryCellOnTheSameGeometry) {
  const auto chart = std::make_shared<const core::Grid>(
      7, 5, 25.0, std::vector<std::int8_t>(35, core::kFree), -3.0, 4.5);
  KnowledgeConfig c;
  c.mode = KnowledgeMode::kUnknown;
  const auto w = knowledge::make_world(chart, c);
  EXPECT_EQ(w.truth, chart);
  EXPECT_EQ(w.believed->width(), 7);
  EXPECT_EQ(w.believed->height(), 5);
  EXPECT_DOUBLE_EQ(w.believed->resolution(), 25.0);
  EXPECT_DOUBLE_EQ(w.believed->origin_x(), -3.0);
  EXPECT_DOUBLE_EQ(w.believed->origin_y(), 4.5);
  EXPECT_EQ(w.believed->occupancy(), std::vector<std::int8_t>(35, core::kUnknown));
  const auto k = knowledge::make_world(kornati(), c);
  EXPECT_EQ(knowledge::count_cells(*k.truth, *k.believed).unknown,
            kornati()->width() * kornati()->height());
}

TEST(KnowledgeModes, PartialWithEveryPerturbationOffEqualsTheChart) {
  const auto w = knowledge::make_world(kornati(), partial(3, [](auto&) {}));
  EXPECT_EQ(w.truth->occupancy(), kornati()->occupancy());
  EXPECT_EQ(w.believed->occupancy(), kornati()->occupancy());
}

TEST(KnowledgeModes, ParsesAndNamesModes) {
  EXPECT_EQ(knowledge::parse_knowledge_mode("partial"), KnowledgeMode::kPartial);
  EXPECT_STREQ(knowledge::to_string(KnowledgeMode::kUnknown), "unknown");
  const auto err = error_of([] { knowledge::parse_knowledge_mode("oracle"); });
  EXPECT_NE(err.find("knowledge.mode: expected known, partial or unknown, got \"oracle\""),
            std::string::npos)
      << err;
}

TEST(KnowledgeDeterminism, SameChartAndConfigGiveByteIdenticalGrids) {
  for (const auto& chart : {kornati(), load("zhoushan")}) {
    const auto a = knowledge::make_world(chart, everything_on(7));
    const auto b = knowledge::make_world(chart, everything_on(7));
    EXPECT_EQ(a.truth->occupancy(), b.truth->occupancy());
    EXPECT_EQ(a.believed->occupancy(), b.believed->occupancy());
  }
}

TEST(KnowledgeDeterminism, DifferentSeedsGiveDifferentGrids) {
  const auto a = knowledge::make_world(kornati(), everything_on(7));
  const auto b = knowledge::make_world(kornati(), everything_on(8));
  EXPECT_NE(a.truth->occupancy(), b.truth->occupancy());
  EXPECT_NE(a.believed->occupancy(), b.believed->occupancy());
}

TEST(KnowledgeDeterminism, EachPerturbationDrawsFromItsOwnStream) {
  // More phantom land moves no rock and no unknown disc.
  const auto a = knowledge::make_world(kornati(), everything_on(7));
  auto more = everything_on(7);
  more.perturbations.phantom_land = 9;
  const auto b = knowledge::make_world(kornati(), more);
  EXPECT_EQ(a.truth->occupancy(), b.truth->occupancy());
  for (std::size_t i = 0; i < a.believed->occupancy().size(); ++i) {
    if (a.believed->occupancy()[i] == core::kUnknown) {
      EXPECT_EQ(b.believed->occupancy()[i], core::kUnknown);
    }
  }
}

TEST(UnchartedRocks, AreAddedToTheTruthInOpenWaterOnly) {
  const auto w =
      knowledge::make_world(kornati(), partial(5, [](auto& p) { p.uncharted_rocks = 25; }));
  EXPECT_EQ(w.believed->occupancy(), kornati()->occupancy());
  const auto cells = changed(*kornati(), *w.truth);
  for (const int i : cells) {
    EXPECT_TRUE(kornati()->is_water(kornati()->cell_at(i)));
    EXPECT_EQ(w.truth->occupancy()[i], core::kOccupied);
  }
  // Each rock's ring was water when it was placed, so rocks never touch each other or land.
  const auto rocks = groups(*kornati(), cells);
  ASSERT_EQ(rocks.size(), 25u);
  for (const auto& rock : rocks) {
    EXPECT_GE(rock.size(), 1u);
    EXPECT_LE(rock.size(), 3u);
    for (const int i : rock) {
      const auto c = kornati()->cell_at(i);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const core::Cell n{c.x + dx, c.y + dy};
          ASSERT_TRUE(kornati()->in_bounds(n));
          EXPECT_TRUE(kornati()->is_water(n));
        }
    }
  }
  const auto n = knowledge::count_cells(*w.truth, *w.believed);
  EXPECT_EQ(n.uncharted_land, static_cast<int>(cells.size()));
  EXPECT_EQ(n.phantom_land + n.unknown, 0);
}

TEST(UnchartedRocks, NeverDisconnectWaterUnderEitherCornerRule) {
  for (const auto& name : {"kornati", "zhoushan", "stockholm"}) {
    const auto chart = load(name);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto w = knowledge::make_world(chart, partial(seed, [](auto& p) {
                                             p.uncharted_rocks = 150;
                                             p.rock_max_cells = 6;
                                           }));
      SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed));
      expect_connectivity_kept(*chart, *w.truth, false);
      expect_connectivity_kept(*chart, *w.truth, true);
    }
  }
}

TEST(UnchartedRocks, LeaveANarrowChannelOpen) {
  // Two 7x7 basins joined by a channel one cell wide: no rock may go in the channel.
  std::vector<core::Cell> land = block(7, 0, 5, 7);
  land.erase(std::remove_if(land.begin(), land.end(), [](core::Cell c) { return c.y == 3; }),
             land.end());
  const auto chart = grid_with_land(19, 7, land);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto w =
        knowledge::make_world(chart, partial(seed, [](auto& p) { p.uncharted_rocks = 2; }));
    expect_connectivity_kept(*chart, *w.truth, false);
    for (int x = 7; x < 12; ++x) EXPECT_TRUE(w.truth->is_water({x, 3}));
  }
}

TEST(UnchartedRocks, MoreThanFitIsAnErrorNamingTheKey) {
  const auto err = error_of([] {
    knowledge::make_world(water_grid(4, 4), partial(1, [](auto& p) { p.uncharted_rocks = 3; }));
  });
  EXPECT_NE(err.find("knowledge.uncharted_rocks: 3 rocks asked for, but only"), std::string::npos)
      << err;
}

TEST(UnchartedIslands, RemoveWholeSmallRealIslandsFromTheBelievedChart) {
  const auto w =
      knowledge::make_world(kornati(), partial(2, [](auto& p) { p.uncharted_islands = 4; }));
  EXPECT_EQ(w.truth->occupancy(), kornati()->occupancy());
  const auto cells = changed(*kornati(), *w.believed);
  for (const int i : cells) {
    EXPECT_EQ(kornati()->occupancy()[i], core::kOccupied);
    EXPECT_EQ(w.believed->occupancy()[i], core::kFree);
  }
  const auto islands = groups(*kornati(), cells);
  ASSERT_EQ(islands.size(), 4u);
  for (const auto& island : islands) {
    EXPECT_LE(island.size(), 60u);
    for (const int i : island) {
      const auto c = kornati()->cell_at(i);
      EXPECT_TRUE(c.x > 0 && c.y > 0 && c.x < kornati()->width() - 1 &&
                  c.y < kornati()->height() - 1);
      // Whole islands: no chart land 8-adjacent to a removed cell is left on the believed chart.
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) EXPECT_TRUE(w.believed->is_water({c.x + dx, c.y + dy}));
    }
  }
  EXPECT_EQ(knowledge::count_cells(*w.truth, *w.believed).uncharted_land,
            static_cast<int>(cells.size()));
}

TEST(UnchartedIslands, SkipIslandsTooLargeOrOnTheEdge) {
  // A 2x2 island, a 3x3 island, and a 1-cell island on the west edge.
  auto land = block(2, 2, 2, 2);
  for (const auto& c : block(6, 2, 3, 3)) land.push_back(c);
  land.push_back({0, 6});
  const auto chart = grid_with_land(12, 8, land);
  const auto w = knowledge::make_world(chart, partial(1, [](auto& p) {
                                         p.uncharted_islands = 1;
                                         p.max_island_cells = 4;
                                       }));
  EXPECT_EQ(changed(*chart, *w.believed).size(), 4u);
  EXPECT_TRUE(w.believed->is_water({2, 2}));
  const auto err = error_of([&] {
    knowledge::make_world(chart, partial(1, [](auto& p) {
                            p.uncharted_islands = 2;
                            p.max_island_cells = 4;
                          }));
  });
  EXPECT_NE(err.find("knowledge.uncharted_islands: 2 islands asked for, but the chart has only 1"),
            std::string::npos)
      << err;
}

TEST(CoastlineShift, DilatesByChebyshevDistance) {
  const auto chart = grid_with_land(11, 11, {{5, 5}});
  const auto w =
      knowledge::make_world(chart, partial(1, [](auto& p) { p.coastline_shift_cells = 2; }));
  EXPECT_EQ(w.truth->occupancy(), chart->occupancy());
  EXPECT_EQ(w.believed->water_cell_count(), 121 - 25);
  for (const auto& c : block(3, 3, 5, 5)) EXPECT_FALSE(w.believed->is_water(c));
  EXPECT_EQ(knowledge::count_cells(*w.truth, *w.believed).phantom_land, 24);
}

TEST(CoastlineShift, ErodesByChebyshevDistance) {
  const auto chart = grid_with_land(11, 11, block(3, 3, 5, 5));
  const auto w =
      knowledge::make_world(chart, partial(1, [](auto& p) { p.coastline_shift_cells = -1; }));
  EXPECT_EQ(w.believed->water_cell_count(), 121 - 9);
  for (const auto& c : block(4, 4, 3, 3)) EXPECT_FALSE(w.believed->is_water(c));
  EXPECT_EQ(knowledge::count_cells(*w.truth, *w.believed).uncharted_land, 16);
}

TEST(CoastlineShift, LeavesUnknownCellsAlone) {
  std::vector<std::int8_t> occ(9, core::kFree);
  occ[0] = core::kOccupied;
  occ[8] = core::kUnknown;
  const auto chart = std::make_shared<const core::Grid>(3, 3, 1.0, occ);
  const auto w =
      knowledge::make_world(chart, partial(1, [](auto& p) { p.coastline_shift_cells = 1; }));
  EXPECT_EQ(w.believed->occupancy()[8], core::kUnknown);
  EXPECT_EQ(w.believed->occupancy()[4], core::kOccupied);
}

TEST(CoastlineShift, ThatLeavesNoWaterIsAnErrorNamingKeyAndValue) {
  const auto err = error_of([] {
    knowledge::make_world(kornati(), partial(1, [](auto& p) { p.coastline_shift_cells = 500; }));
  });
  EXPECT_NE(err.find("knowledge.coastline_shift_cells: 500 leaves no water on the believed chart"),
            std::string::npos)
      << err;
}

TEST(PhantomLand, IsChartedOnlyOverTrueWater) {
  const auto w = knowledge::make_world(kornati(), partial(4, [](auto& p) {
                                         p.phantom_land = 6;
                                         p.phantom_radius_cells = 3;
                                       }));
  EXPECT_EQ(w.truth->occupancy(), kornati()->occupancy());
  const auto cells = changed(*kornati(), *w.believed);
  EXPECT_GT(cells.size(), 0u);
  EXPECT_LE(cells.size(), 6u * 29u);  // 29 cells within 3 of a centre
  for (const int i : cells) {
    EXPECT_TRUE(w.truth->is_water(w.truth->cell_at(i)));
    EXPECT_EQ(w.believed->occupancy()[i], core::kOccupied);
  }
  EXPECT_EQ(knowledge::count_cells(*w.truth, *w.believed).phantom_land,
            static_cast<int>(cells.size()));
}

TEST(PhantomLand, DiscsHaveTheDocumentedSize) {
  const auto one = knowledge::make_world(water_grid(30, 30), partial(1, [](auto& p) {
                                           p.phantom_land = 1;
                                           p.phantom_radius_cells = 0;
                                         }));
  EXPECT_EQ(one.believed->water_cell_count(), 900 - 1);
  // Radius 2 away from the edges: 13 cells. Centres on a 5x5 water pond in land.
  std::vector<core::Cell> land;
  for (const auto& c : block(0, 0, 9, 9))
    if (c.x < 2 || c.y < 2 || c.x > 6 || c.y > 6) land.push_back(c);
  const auto pond = grid_with_land(9, 9, land);
  const auto w = knowledge::make_world(pond, partial(3, [](auto& p) {
                                         p.phantom_land = 1;
                                         p.phantom_radius_cells = 1;
                                       }));
  const auto n = changed(*pond, *w.believed).size();
  EXPECT_TRUE(n == 3u || n == 4u || n == 5u) << n;  // corner, edge or inner centre of the pond
}

TEST(PhantomLand, ThatCoversAllWaterIsAnError) {
  const auto err = error_of([] {
    knowledge::make_world(water_grid(3, 3), partial(1, [](auto& p) {
                            p.phantom_land = 1;
                            p.phantom_radius_cells = 5;
                          }));
  });
  EXPECT_NE(err.find("knowledge.phantom_land: 1 leaves no water on the believed chart"),
            std::string::npos)
      << err;
}

TEST(UnknownRegions, MarkDiscsUnknownOnTheBelievedChartOnly) {
  const auto w = knowledge::make_world(kornati(), partial(6, [](auto& p) {
                                         p.unknown_regions = 3;
                                         p.unknown_radius_cells = 4;
                                       }));
  EXPECT_EQ(w.truth->occupancy(), kornati()->occupancy());
  const auto cells = changed(*kornati(), *w.believed);
  EXPECT_GT(cells.size(), 0u);
  EXPECT_LE(cells.size(), 3u * 49u);  // 49 cells within 4 of a centre
  for (const int i : cells) EXPECT_EQ(w.believed->occupancy()[i], core::kUnknown);
  const auto one = knowledge::make_world(water_grid(10, 10), partial(1, [](auto& p) {
                                           p.unknown_regions = 1;
                                           p.unknown_radius_cells = 0;
                                         }));
  EXPECT_EQ(knowledge::count_cells(*one.truth, *one.believed).unknown, 1);
  const auto err = error_of([] {
    knowledge::make_world(water_grid(4, 4), partial(1, [](auto& p) {
                            p.unknown_regions = 1;
                            p.unknown_radius_cells = 10;
                          }));
  });
  EXPECT_NE(err.find("knowledge.unknown_regions: 1 leaves no water on the believed chart"),
            std::string::npos)
      << err;
}

TEST(KnowledgeAllOn, ClassifiesEveryDifferenceAsADocumentedCategory) {
  const auto w = knowledge::make_world(kornati(), everything_on(7));
  const auto n = knowledge::count_cells(*w.truth, *w.believed);
  EXPECT_GT(n.phantom_land, 0);
  EXPECT_GT(n.uncharted_land, 0);
  EXPECT_GT(n.unknown, 0);
  EXPECT_EQ(n.water + n.land + n.phantom_land + n.uncharted_land + n.unknown,
            kornati()->width() * kornati()->height());
  expect_connectivity_kept(*kornati(), *w.truth, false);
}

TEST(KnowledgeErrors, NegativeCountsAndRadiiNameTheKey) {
  const std::vector<std::pair<std::string, std::function<void(knowledge::Perturbations&)>>> cases =
      {
          {"phantom_land", [](auto& p) { p.phantom_land = -1; }},
          {"phantom_radius_cells", [](auto& p) { p.phantom_radius_cells = -1; }},
          {"uncharted_islands", [](auto& p) { p.uncharted_islands = -1; }},
          {"uncharted_rocks", [](auto& p) { p.uncharted_rocks = -1; }},
          {"unknown_regions", [](auto& p) { p.unknown_regions = -1; }},
          {"unknown_radius_cells", [](auto& p) { p.unknown_radius_cells = -1; }},
      };
  for (const auto& [key, set] : cases) {
    // C++17 cannot capture a structured binding (clang refuses; C++20 allows it): by name.
    const auto err = error_of([&set = set] { knowledge::make_world(kornati(), partial(1, set)); });
    EXPECT_NE(err.find("knowledge." + key + ": expected an integer >= 0, got -1"),
              std::string::npos)
        << err;
  }
  EXPECT_NE(error_of([] {
              knowledge::validate(partial(1, [](auto& p) { p.max_island_cells = 0; }));
            }).find("knowledge.max_island_cells: expected an integer >= 1"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              knowledge::validate(partial(1, [](auto& p) { p.rock_max_cells = 51; }));
            }).find("knowledge.rock_max_cells: expected an integer in 1..50 (cells), got 51"),
            std::string::npos);
}

// Each disc, island and rock is drawn one at a time, so 2e9 of them ran on for minutes; and a
// radius near INT_MAX wrapped round in the disc's bounds and painted nothing.
TEST(KnowledgeErrors, HugeCountsAreRefusedAndHugeRadiiCoverTheChart) {
  const std::vector<std::pair<std::string, std::function<void(knowledge::Perturbations&)>>> cases =
      {
          {"phantom_land", [](auto& p) { p.phantom_land = 2'000'000'000; }},
          {"uncharted_islands", [](auto& p) { p.uncharted_islands = 10'001; }},
          {"uncharted_rocks", [](auto& p) { p.uncharted_rocks = 2'000'000'000; }},
          {"unknown_regions", [](auto& p) { p.unknown_regions = 10'001; }},
      };
  for (const auto& [key, set] : cases) {
    const auto err = error_of([&set = set] { knowledge::validate(partial(1, set)); });
    EXPECT_NE(err.find("knowledge." + key + ": expected an integer in 0..10000, got "),
              std::string::npos)
        << err;
  }
  // One disc of radius INT_MAX covers the chart: no water left on the believed chart.
  const std::vector<std::pair<std::string, std::function<void(knowledge::Perturbations&)>>> discs =
      {
          {"phantom_land",
           [](auto& p) { p.phantom_land = 1, p.phantom_radius_cells = 2'147'483'647; }},
          {"unknown_regions",
           [](auto& p) { p.unknown_regions = 1, p.unknown_radius_cells = 2'147'483'647; }},
      };
  for (const auto& [key, set] : discs) {
    const auto err = error_of([&set = set] { knowledge::make_world(kornati(), partial(1, set)); });
    EXPECT_NE(err.find("knowledge." + key + ": 1 leaves no water on the believed chart"),
              std::string::npos)
        << err;
  }
}

TEST(KnowledgeErrors, PerturbationsOutsidePartialModeNameTheKey) {
  auto c = partial(1, [](auto& p) { p.coastline_shift_cells = -2; });
  c.mode = KnowledgeMode::kKnown;
  const auto err = error_of([&] { knowledge::make_world(kornati(), c); });
  EXPECT_NE(
      err.find(
          "knowledge.coastline_shift_cells: -2 is a perturbation, used only with mode: partial"),
      std::string::npos)
      << err;
  EXPECT_THROW(knowledge::make_world(nullptr, {}), std::invalid_argument);
}

namespace {
KnowledgeConfig read(const std::string& yaml) {
  return knowledge::read_knowledge_config(config::ConfigNode::load_string(yaml, "k.yaml"));
}
}  // namespace

TEST(KnowledgeConfigReader, ReadsEveryKey) {
  const auto c = read(
      "mode: partial\nseed: 7\nphantom_land: 4\nphantom_radius_cells: 1\nuncharted_islands: 3\n"
      "max_island_cells: 20\nuncharted_rocks: 10\nrock_max_cells: 2\ncoastline_shift_cells: -1\n"
      "unknown_regions: 2\nunknown_radius_cells: 5\n");
  EXPECT_EQ(c.mode, KnowledgeMode::kPartial);
  EXPECT_EQ(c.seed, 7u);
  const auto& p = c.perturbations;
  EXPECT_EQ(p.phantom_land, 4);
  EXPECT_EQ(p.phantom_radius_cells, 1);
  EXPECT_EQ(p.uncharted_islands, 3);
  EXPECT_EQ(p.max_island_cells, 20);
  EXPECT_EQ(p.uncharted_rocks, 10);
  EXPECT_EQ(p.rock_max_cells, 2);
  EXPECT_EQ(p.coastline_shift_cells, -1);
  EXPECT_EQ(p.unknown_regions, 2);
  EXPECT_EQ(p.unknown_radius_cells, 5);
  EXPECT_EQ(read("mode: unknown\n").mode, KnowledgeMode::kUnknown);
  EXPECT_EQ(read("seed: 3\n").mode, KnowledgeMode::kKnown);
}

TEST(KnowledgeConfigReader, BadInputNamesFileKeyAndValue) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"mode: guess\n", "k.yaml: mode: expected known, partial or unknown, got \"guess\""},
      {"mode: partial\nphantom_lnd: 3\n",
       "k.yaml: phantom_lnd: unknown key (known keys: mode, seed, phantom_land"},
      {"mode: partial\nuncharted_rocks: -4\n",
       "k.yaml: uncharted_rocks: expected an integer >= 0, got -4"},
      {"mode: partial\nunknown_radius_cells: -1\n",
       "k.yaml: unknown_radius_cells: expected an integer >= 0, got -1"},
      {"mode: partial\nrock_max_cells: 0\n",
       "k.yaml: rock_max_cells: expected an integer in 1..50"},
      {"mode: partial\nphantom_land: many\n",
       "k.yaml: phantom_land: expected an integer, found \"many\""},
      {"phantom_land: 2\n",
       "k.yaml: phantom_land: is a perturbation setting, used only with mode: partial (mode is "
       "known)"},
      {"mode: unknown\nphantom_radius_cells: 2\n",
       "k.yaml: phantom_radius_cells: is a perturbation setting"},
      {"seed: -1\n", "k.yaml: seed: must be a non-negative integer, got -1"},
  };
  for (const auto& [yaml, expected] : cases) {
    // C++17 cannot capture a structured binding (clang refuses; C++20 allows it): by name.
    const auto err = error_of([&, &yaml = yaml] { read(yaml); });
    EXPECT_NE(err.find(expected), std::string::npos) << yaml << " -> " << err;
  }
}

TEST(KnowledgeScenarios, ExampleScenariosBuildTheirWorlds) {
  const std::string dir = std::string(USV_SOURCE_DIR) + "/config/scenarios/";
  const auto p = scenario::load_scenario(dir + "kornati_partial.yaml");
  ASSERT_EQ(p.knowledge.mode, KnowledgeMode::kPartial);
  const auto chart = std::make_shared<const core::Grid>(chart_io::load_chart(p.chart_path).grid);
  const auto w = knowledge::make_world(chart, p.knowledge);
  const auto n = knowledge::count_cells(*w.truth, *w.believed);
  EXPECT_GT(n.phantom_land, 0);
  EXPECT_GT(n.uncharted_land, 0);
  EXPECT_GT(n.unknown, 0);
  expect_connectivity_kept(*chart, *w.truth, false);
  const auto u = scenario::load_scenario(dir + "kornati_unknown.yaml");
  EXPECT_EQ(u.knowledge.mode, KnowledgeMode::kUnknown);
  EXPECT_EQ(scenario::load_scenario(dir + "kornati_random.yaml").knowledge.mode,
            KnowledgeMode::kKnown);
}
