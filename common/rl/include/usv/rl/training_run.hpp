#pragma once
// One training run from a TrainConfig to files in an output directory:
//
//   model.safetensors  actor and critic (nn::save_networks); metadata keys
//                      "algorithm", "observation_spec" (JSON), "training_config"
//                      (JSON), "seed"
//   metrics.csv        one row per update (PPO columns: kPpoMetricsColumns)
//   episodes.csv       one row per finished episode: end_step, env, return, length, outcome
//   curve.png          moving-average episode return against env steps
//   summary.json       convergence step, final mean return, success rate, wall time,
//                      steps/s (see summary.hpp for the convergence definition)
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "usv/rl/train_config.hpp"

namespace usv::rl {

// The metrics.csv header of a PPO run (other algorithms: their own value columns
// between global_step and rollout_s).
extern const char* const kPpoMetricsColumns;

struct RunOptions {
  std::filesystem::path out_dir;
  // Called after every update with the env steps so far and a short status text.
  std::function<void(long long steps, const std::string& status)> on_progress;
};

struct RunResult {
  nlohmann::json summary;
  std::filesystem::path model_path;
};

// Throws std::runtime_error naming the directory if it cannot be created or written
// (checked before training starts), config/setup errors as they come.
RunResult run_training(const TrainConfig& config, const RunOptions& options);

}  // namespace usv::rl
