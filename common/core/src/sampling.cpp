#include "usv/core/sampling.hpp"

#include <cmath>
#include <vector>

#include "usv/core/rng.hpp"

namespace usv::core {

std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t index) {
  return mix_seed(run_seed, index + 1);
}

StartGoal sample_start_goal(const Grid& grid, const WaterComponents& components,
                            const SamplingConfig& config, std::uint64_t seed) {
  std::vector<int> water;
  water.reserve(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int i = 0; i < grid.width() * grid.height(); ++i) {
    const int id = components.id(grid.cell_at(i));
    if (id >= 0 && components.members(id).size() > 1) water.push_back(i);
  }
  if (water.empty()) {
    throw SamplingError("the chart has no two connected water cells to start and end at");
  }
  const double res = grid.resolution();
  const double min_cells = config.min_separation_m / res;
  const double max_cells = config.max_separation_m > 0 ? config.max_separation_m / res : 0.0;
  Rng rng(seed);
  for (int attempt = 0; attempt < config.max_attempts; ++attempt) {
    const Cell start = grid.cell_at(water[rng.uniform_int(water.size())]);
    const auto& same = components.members(components.id(start));
    const Cell goal = grid.cell_at(same[rng.uniform_int(same.size())]);
    const double d = std::hypot(double(goal.x - start.x), double(goal.y - start.y));
    if (goal == start || d < min_cells) continue;
    if (max_cells > 0 && d > max_cells) continue;
    return {start, goal};
  }
  throw SamplingError("no start/goal pair " + std::to_string(config.min_separation_m) +
                      " m or more apart" +
                      (max_cells > 0 ? " and at most " + std::to_string(config.max_separation_m) + " m"
                                     : std::string()) +
                      " found in " + std::to_string(config.max_attempts) +
                      " attempts: lower min_separation_m or use a larger chart");
}

}  // namespace usv::core
