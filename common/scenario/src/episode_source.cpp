#include "usv/scenario/episode_source.hpp"

#include "usv/core/episode.hpp"

namespace usv::scenario {

namespace {
void check_cell(const core::Grid& grid, core::Cell c, const std::string& what) {
  if (!grid.in_bounds(c)) {
    throw core::EpisodeSetupError(what + " " + core::to_string(c) + " is off the chart (" +
                                  std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
                                  " cells; x from the west edge, y from the south edge)");
  }
  if (!grid.is_water(c)) throw core::EpisodeSetupError(what + " " + core::to_string(c) + " is on land");
}
}  // namespace

EpisodeSource::EpisodeSource(const core::Grid& grid, const core::EpisodeConfig& episode,
                             const StartGoalConfig& start_goal, std::uint64_t seed)
    : grid_(grid), config_(start_goal), seed_(seed), components_(grid, episode.motion) {
  for (std::size_t i = 0; i < config_.pairs.size(); ++i) {
    const auto& p = config_.pairs[i];
    const std::string which = "start_goal.pairs[" + std::to_string(i) + "]";
    check_cell(grid, p.start, which + " start");
    check_cell(grid, p.goal, which + " goal");
    if (p.start == p.goal) throw core::EpisodeSetupError(which + ": start and goal are the same cell");
    if (!components_.connected(p.start, p.goal)) {
      throw core::EpisodeSetupError(which + ": no water path from " + core::to_string(p.start) +
                                    " to " + core::to_string(p.goal));
    }
  }
}

core::StartGoal EpisodeSource::episode(int index) const {
  if (config_.mode == StartGoalMode::kFixed) {
    return config_.pairs[static_cast<std::size_t>(index) % config_.pairs.size()];
  }
  return core::sample_start_goal(grid_, components_, config_.sampling,
                                 core::episode_seed(seed_, static_cast<std::uint64_t>(index)));
}

}  // namespace usv::scenario
