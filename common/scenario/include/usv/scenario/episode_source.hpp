#pragma once
// Start and goal of episode i of a run, on a given chart. Checks a scenario's fixed
// pairs against the chart once, so a bad pair fails before any episode runs.
#include <cstdint>
#include <stdexcept>

#include "usv/core/components.hpp"
#include "usv/core/grid.hpp"
#include "usv/scenario/scenario.hpp"

namespace usv::scenario {

class EpisodeSource {
 public:
  // Throws core::EpisodeSetupError for a fixed start or goal off the chart, on land,
  // or with no water path between them.
  EpisodeSource(const core::Grid& grid, const core::EpisodeConfig& episode,
                const StartGoalConfig& start_goal, std::uint64_t seed);

  core::StartGoal episode(int index) const;
  const core::WaterComponents& components() const { return components_; }

 private:
  const core::Grid& grid_;
  StartGoalConfig config_;
  std::uint64_t seed_;
  core::WaterComponents components_;
};

}  // namespace usv::scenario
