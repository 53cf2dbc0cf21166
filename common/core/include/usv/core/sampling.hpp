#pragma once
// Seeded start/goal sampling: both on water, in the same connected component, at
// least (and optionally at most) a given distance apart.
#include <cstdint>
#include <stdexcept>

#include "usv/core/components.hpp"
#include "usv/core/grid.hpp"

namespace usv::core {

struct SamplingConfig {
  double min_separation_m = 500.0;
  double max_separation_m = 0.0;  // 0: no upper bound
  int max_attempts = 10000;
};

struct StartGoal {
  Cell start;
  Cell goal;
};

class SamplingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Draws one pair with the given generator state. Throws SamplingError when no pair
// satisfying the distances is found within max_attempts.
StartGoal sample_start_goal(const Grid& grid, const WaterComponents& components,
                            const SamplingConfig& config, std::uint64_t seed);

// The seed of episode `index` of a run seeded with `run_seed`: each episode has its
// own stream, so episode k is the same whatever happened in episodes 0..k-1.
std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t index);

}  // namespace usv::core
