#include "usv/core/belief_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "usv/core/radar.hpp"

using namespace usv;
using core::Cell;

namespace {
// 5 x 3, land in the middle column: . . # . .
core::Grid column_chart() {
  std::vector<std::int8_t> occ(15, core::kFree);
  for (int y = 0; y < 3; ++y) occ[static_cast<std::size_t>(y * 5 + 2)] = core::kOccupied;
  return core::Grid(5, 3, 10.0, occ);
}
bool has(const std::vector<Cell>& v, Cell c) { return std::find(v.begin(), v.end(), c) != v.end(); }
}  // namespace

// D* Lite with a cost for unseen charted land needs to hear of land the radar shows for
// the first time even when the chart had it right; `changed` alone does not say that.
TEST(BeliefMap, ReportsCellsSeenForTheFirstTimeApartFromCellsThatChanged) {
  const core::Grid truth = column_chart();
  auto believed_occ = truth.occupancy();
  believed_occ[1 * 5 + 1] = core::kOccupied;  // phantom land at (1, 1)
  const core::Grid believed(5, 3, 10.0, believed_occ);
  core::BeliefMap belief;
  belief.reset(believed);
  core::RadarConfig radar;
  radar.range_m = 15.0;  // one cell: 3 x 3
  std::vector<Cell> changed, first_seen;
  belief.observe(core::radar_scan(truth, {1, 1}, radar), {1, 1}, &changed, &first_seen);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0], (Cell{1, 1}));
  EXPECT_EQ(first_seen.size(), 8u);      // the other eight cells of the 3 x 3, the chart right
  EXPECT_TRUE(has(first_seen, {2, 1}));  // charted land, now seen
  EXPECT_FALSE(has(first_seen, {1, 1}));
  EXPECT_TRUE(belief.seen({2, 1}));
  EXPECT_FALSE(belief.seen({3, 1}));
  // Seen again: nothing new.
  changed.clear();
  first_seen.clear();
  belief.observe(core::radar_scan(truth, {1, 1}, radar), {1, 1}, &changed, &first_seen);
  EXPECT_TRUE(changed.empty());
  EXPECT_TRUE(first_seen.empty());
}

TEST(BeliefMap, FirstSeenMayBeTheSameVectorAsChanged) {
  const core::Grid truth = column_chart();
  core::BeliefMap belief;
  belief.reset(core::Grid(5, 3, 10.0, std::vector<std::int8_t>(15, core::kUnknown)));
  core::RadarConfig radar;
  radar.range_m = 15.0;
  std::vector<Cell> both;
  belief.observe(core::radar_scan(truth, {1, 1}, radar), {1, 1}, &both, &both);
  EXPECT_EQ(both.size(), 9u);  // all unknown before: every cell changed, each once
}
