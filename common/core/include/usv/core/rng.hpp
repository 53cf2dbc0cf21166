#pragma once
// A small random generator with its own distributions, so that the same seed gives
// the same episodes on every standard library (std::uniform_int_distribution is
// implementation-defined).
#include <cstdint>

namespace usv::core {

// splitmix64: turns (seed, stream) into well-mixed 64-bit seeds.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  // Uniform in [0, n), unbiased (rejection); n > 0.
  std::uint64_t uniform_int(std::uint64_t n);
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();

  // For <random> distributions (UniformRandomBitGenerator).
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return next(); }

 private:
  std::uint64_t s_[4];
};

}  // namespace usv::core
