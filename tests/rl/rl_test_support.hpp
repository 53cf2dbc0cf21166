#pragma once
// Small charts, scenarios and training configs written to a per-test directory, so
// the tests run whole training runs without the shipped charts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "usv/config/config_node.hpp"
#include "usv/rl/train_config.hpp"

namespace usv::rl::test {

using TempDir = usv::testing::TempDir;

// A chart from rows of '.' (water) and '#' (land), first row = northern edge, as a
// PGM image plus its map_server YAML (resolution 100 m).
inline std::filesystem::path write_chart(const TempDir& dir, const std::string& name,
                                         const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (const auto& r : rows) {
    for (char c : r) pgm.push_back(c == '#' ? static_cast<char>(0) : static_cast<char>(255));
  }
  dir.write(name + ".pgm", pgm);
  return dir.write(name + ".yaml", "image: " + name +
                                       ".pgm\nresolution: 100\norigin: [0.0, 0.0, 0.0]\n"
                                       "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

// An 8x8 open chart with a short wall in the middle.
inline std::filesystem::path write_small_chart(const TempDir& dir) {
  return write_chart(dir, "small",
                     {"........", "........", "........", "...##...", "...##...", "........",
                      "........", "........"});
}

inline std::filesystem::path write_scenario(const TempDir& dir, const std::string& chart_file,
                                            const std::string& start_goal =
                                                "start_goal:\n  mode: fixed\n  pairs:\n"
                                                "    - {start: [1, 3], goal: [6, 4]}\n") {
  return dir.write("scenario.yaml", "chart: " + chart_file +
                                        "\nstep_limit: 40\nradar: {range_m: 150}\n" + start_goal);
}

// The small chart and its fixed pair with the soft r1 (+1 / -1.5 instead of the paper's
// +5 / -7, whose zigzags and loops pay more than the goal within 40 steps, see
// common/rl/README.md); the off-policy learners find those exploits here.
inline void write_soft_r1_scenario(const TempDir& dir) {
  const auto chart = write_small_chart(dir);
  write_scenario(dir, chart.filename().string(),
                 "reward: {closer: 1, not_closer: -1.5}\nstart_goal:\n  mode: fixed\n  pairs:\n"
                 "    - {start: [1, 3], goal: [6, 4]}\n");
}

// A complete training config for the small chart; `extra` is appended (top-level keys).
inline std::string small_train_yaml(long long steps, const std::string& mode = "egocentric",
                                    const std::string& sensing = "true", int threads = 2) {
  return "algorithm: ppo\nscenario: scenario.yaml\nseed: 3\ntotal_steps: " + std::to_string(steps) +
         "\nthreads: " + std::to_string(threads) + "\nobservation: {mode: " + mode +
         ", sensing: " + sensing +
         "}\nnetwork: {conv_channels: [4], hidden: [32, 32], activation: tanh}\n"
         "ppo: {n_envs: 4, n_steps: 64, epochs: 4, minibatches: 2, actor_lr: 0.001, critic_lr: "
         "0.001}\n"
         "convergence: {window: 20, band: 0.1}\n";
}

// Writes `yaml` as train.yaml and expects load_train_config to fail with a ConfigError
// whose message names the file, `key` and `text`.
inline void expect_train_config_error(const TempDir& dir, const std::string& yaml,
                                      const std::string& key, const std::string& text) {
  const auto file = dir.write("train.yaml", yaml);
  try {
    load_train_config(file);
    ADD_FAILURE() << "no error for\n" << yaml;
  } catch (const config::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find(text), std::string::npos) << msg;
    EXPECT_NE(msg.find("train.yaml"), std::string::npos) << msg;
  }
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace usv::rl::test
