#include "usv/rl/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "usv/core/episode.hpp"

namespace usv::rl {
namespace {

// 5x5 chart, land at (3, 2) only.
std::shared_ptr<const core::Grid> small_grid() {
  std::vector<std::int8_t> occ(25, core::kFree);
  occ[2 * 5 + 3] = core::kOccupied;
  return std::make_shared<const core::Grid>(5, 5, 100.0, occ);
}

core::EpisodeConfig radar_cfg(double range_m) {
  core::EpisodeConfig cfg;
  cfg.radar.range_m = range_m;
  return cfg;
}

TEST(ObservationEncoder, PaperModeGivesObstacleImageThenCellAndDistance) {
  const auto grid = small_grid();
  const auto cfg = radar_cfg(150.0);  // 1.5 cells: half size 1, corners within range
  core::Episode env(grid, cfg);
  env.reset({2, 2}, {4, 4});
  const auto spec = make_observation_spec(ObservationMode::kPaper, true, *grid, cfg);
  ASSERT_EQ(spec.radar_half_size, 1);
  ASSERT_EQ(spec.input_dim(), 9 + 3);
  std::vector<float> x(static_cast<std::size_t>(spec.input_dim()));
  encode_observation(spec, env.observation(), x.data());
  // Row dy = 0 (the middle row), dx = +1 is the land cell (3, 2).
  const std::vector<float> image{0, 0, 0, 0, 0, 1, 0, 0, 0};
  for (int i = 0; i < 9; ++i)
    EXPECT_EQ(x[static_cast<std::size_t>(i)], image[static_cast<std::size_t>(i)]) << i;
  EXPECT_FLOAT_EQ(x[9], 0.5f);   // x = 2 of 0..4
  EXPECT_FLOAT_EQ(x[10], 0.5f);  // y = 2 of 0..4
  EXPECT_NEAR(x[11], std::hypot(2.0, 2.0) / std::hypot(5.0, 5.0), 1e-6);
}

TEST(ObservationEncoder, EgocentricModeGivesGoalDirectionAsCosineAndSine) {
  const auto grid = small_grid();
  const auto cfg = radar_cfg(150.0);
  core::Episode env(grid, cfg);
  env.reset({2, 2}, {4, 4});
  const auto spec = make_observation_spec(ObservationMode::kEgocentric, true, *grid, cfg);
  std::vector<float> x(static_cast<std::size_t>(spec.input_dim()));
  encode_observation(spec, env.observation(), x.data());
  EXPECT_NEAR(x[9], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(x[10], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(x[11], 0.4, 1e-6);
}

TEST(ObservationEncoder, TreatsCornersBeyondTheRadiusAsFreeAndTheChartEdgeAsObstacle) {
  const auto grid = small_grid();
  const auto cfg = radar_cfg(100.0);  // exactly one cell: the diagonal corners are unknown
  core::Episode env(grid, cfg);
  env.reset({0, 0}, {4, 4});
  const auto spec = make_observation_spec(ObservationMode::kPaper, true, *grid, cfg);
  std::vector<float> x(static_cast<std::size_t>(spec.input_dim()));
  encode_observation(spec, env.observation(), x.data());
  // dy = -1 row: corner (unknown) 0, south of the USV off-chart 1, corner 0.
  EXPECT_EQ(x[0], 0.0f);
  EXPECT_EQ(x[1], 1.0f);
  EXPECT_EQ(x[2], 0.0f);
  EXPECT_EQ(x[3], 1.0f);  // west, off-chart
}

TEST(ObservationEncoder, WithoutSensingHasOnlyTheScalars) {
  const auto grid = small_grid();
  const auto spec = make_observation_spec(ObservationMode::kPaper, false, *grid, radar_cfg(150));
  EXPECT_EQ(spec.image_size(), 0);
  EXPECT_EQ(spec.input_dim(), 3);
  // No radar size to disagree with.
  EXPECT_NO_THROW(check_compatible(spec, *grid, radar_cfg(500)));
}

TEST(ObservationSpec, SurvivesAJsonRoundTrip) {
  const auto grid = small_grid();
  const auto spec =
      make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar_cfg(250));
  EXPECT_EQ(observation_spec_from_json(to_json(spec)), spec);
  EXPECT_EQ(to_json(spec)["image"], nlohmann::json::array({1, 5, 5}));
}

TEST(ObservationSpec, RejectsAnUnknownModeAndMissingKeys) {
  auto j =
      to_json(make_observation_spec(ObservationMode::kPaper, true, *small_grid(), radar_cfg(150)));
  j["mode"] = "bird";
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
  j.erase("mode");
  EXPECT_THROW(observation_spec_from_json(j), std::invalid_argument);
  EXPECT_THROW(observation_mode_from_string("Paper"), std::invalid_argument);
}

TEST(ObservationSpec, ReportsAnotherRadarSizeAsAMismatch) {
  const auto grid = small_grid();
  const auto spec =
      make_observation_spec(ObservationMode::kEgocentric, true, *grid, radar_cfg(150));
  EXPECT_NO_THROW(check_compatible(spec, *grid, radar_cfg(199)));
  try {
    check_compatible(spec, *grid, radar_cfg(250));
    FAIL() << "no error";
  } catch (const ObservationSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("half size 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gives half size 2"), std::string::npos) << e.what();
  }
}

TEST(ObservationSpec, PaperModeRejectsAChartOfAnotherSize) {
  const auto spec =
      make_observation_spec(ObservationMode::kPaper, true, *small_grid(), radar_cfg(150));
  const core::Grid other(6, 5, 100.0, std::vector<std::int8_t>(30, core::kFree));
  EXPECT_THROW(check_compatible(spec, other, radar_cfg(150)), ObservationSpecError);
  auto ego = spec;
  ego.mode = ObservationMode::kEgocentric;
  EXPECT_NO_THROW(check_compatible(ego, other, radar_cfg(150)));
}

}  // namespace
}  // namespace usv::rl
