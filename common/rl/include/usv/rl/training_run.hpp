#pragma once
// One training run from a TrainConfig to files in an output directory:
//
//   model.safetensors  actor and critic (nn::save_networks); metadata keys
//                      "algorithm", "observation_spec" (JSON), "training_config"
//                      (JSON), "seed"
//   metrics.csv        one row per update: update, global_step, the learner's values
//                      (MetricsRow::values, in its order), rollout_s, update_s, steps_per_s
//   episodes.csv       one row per finished episode: end_step, env, return, length, outcome,
//                      chart (the training chart the env was on)
//   curve.png          moving-average episode return against env steps
//   summary.json       convergence step, final mean return, success rate, wall time,
//                      steps/s (see summary.hpp for the convergence definition)
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "usv/rl/curve.hpp"
#include "usv/rl/train_config.hpp"
#include "usv/rl/vec_env.hpp"

namespace usv::rl {

// The learner as the paper names it, for legends and tables: "CNN-PPO" where the network
// convolves an image, "PPO", "DQN" or "SAC" otherwise.
std::string learner_name(const TrainConfig& config, const ObservationSpec& spec);

struct RunOptions {
  std::filesystem::path out_dir;
  // Called after every update with the env steps so far and a short status text.
  std::function<void(long long steps, const std::string& status)> on_progress;
  // Every this many env steps (0: never), and at the end, write
  // out_dir/checkpoint.safetensors (+ .optimizer): PPO only.
  long long checkpoint_every = 0;
  // Continue the run in out_dir from its checkpoint: the config must be the one it was
  // started with (total_steps and threads may differ); metrics.csv and episodes.csv
  // are appended to.
  bool resume = false;
  // Called before training with each warning about the setup, e.g. a radar too short to see
  // a diagonal move on some chart's cells (core::radar_coverage_warning), as usv eval warns.
  std::function<void(const std::string& warning)> on_warning = nullptr;
};

struct RunResult {
  nlohmann::json summary;
  std::filesystem::path model_path;
  CurveSeries curve;  // what curve.png shows
};

// Throws std::runtime_error naming the directory if it cannot be created or written
// (checked before training starts), config/setup errors as they come.
// The run's training worlds: every scenario chart and generated archipelago, once per
// knowledge entry (truth for the episodes, believed chart for the memory).
TrainingCharts training_charts(const TrainConfig& config);

RunResult run_training(const TrainConfig& config, const RunOptions& options);

// Draws run_dir/curve.png again (or `out`) from the run's episodes.csv and summary.json, with
// the curve's current rules (return_curve in summary.hpp): for runs made before them.
// Throws std::runtime_error naming the file that is missing or malformed.
void redraw_curve(const std::filesystem::path& run_dir, const std::filesystem::path& out = {});

// An experiment file runs several training configs over several seeds:
//
//   runs:                                  # one row of the table each
//     - {name: CNN-PPO, config: ../train/cnn_ppo_zhoushan.yaml}
//     - {name: PPO, config: ../train/ppo_zhoushan.yaml}
//   seeds: [1, 2, 3]
//   total_steps: 300000                    # optional: replaces every config's
//
// Writes DIR/<name>_seed<S>/ (a training run each), DIR/results.md (per run: mean and
// standard deviation over seeds of convergence step, final mean return, success rate,
// wall time, steps/s) and DIR/curves.png (every run's seed-mean curve).
struct ExperimentRun {
  std::string name;
  std::filesystem::path config;
};
struct Experiment {
  std::vector<ExperimentRun> runs;
  std::vector<std::uint64_t> seeds{1};
  long long total_steps = 0;  // 0: each config's own
};
Experiment load_experiment(const std::filesystem::path& path);
// Returns the Markdown table it wrote to results.md.
std::string run_experiment(const Experiment& experiment, const RunOptions& options,
                           const std::function<void(const std::string& what)>& on_run = nullptr);

}  // namespace usv::rl
