// usv train --checkpoint-every / --resume: PPO's networks, optimisers and sampling
// stream survive a stop; another config or a cut-short checkpoint is refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "usv/nn/model_file.hpp"
#include "usv/nn/safetensors.hpp"
#include "rl_test_support.hpp"
#include "usv/rl/learner.hpp"
#include "usv/rl/policy_planner.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto chart = test::write_small_chart(dir_);
    test::write_scenario(dir_, chart.filename().string());
  }
  TrainConfig config(long long steps, const std::string& mode = "egocentric") {
    return load_train_config(dir_.write("train.yaml", test::small_train_yaml(steps, mode)));
  }
  std::size_t lines(const std::filesystem::path& p) {
    std::ifstream f(p);
    return static_cast<std::size_t>(std::count(std::istreambuf_iterator<char>(f), {}, '\n'));
  }
  TempDir dir_;
};

TEST_F(Checkpoint, AResumedRunContinuesFromTheStepItStoppedAt) {
  RunOptions options;
  options.out_dir = dir_.path() / "run";
  options.checkpoint_every = 256;
  run_training(config(512), options);
  const auto ckpt = options.out_dir / "checkpoint.safetensors";
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  ASSERT_TRUE(std::filesystem::exists(ckpt.string() + ".optimizer"));
  EXPECT_EQ(nn::load_safetensors(ckpt.string()).metadata.at("completed_updates"), "2");
  // A checkpoint is also a model the policy planner can run.
  EXPECT_NO_THROW(PolicyPlanner(ckpt.string(), true, 1));
  const auto metrics_before = lines(options.out_dir / "metrics.csv");
  const auto episodes_before = lines(options.out_dir / "episodes.csv");

  options.resume = true;
  const auto result = run_training(config(1024), options);
  EXPECT_EQ(result.summary.at("resumed_at_step").get<long long>(), 512);
  EXPECT_EQ(result.summary.at("total_steps").get<long long>(), 1024);
  EXPECT_EQ(lines(options.out_dir / "metrics.csv"), metrics_before + 2);  // two more updates
  EXPECT_GT(lines(options.out_dir / "episodes.csv"), episodes_before);
  EXPECT_EQ(nn::load_safetensors(ckpt.string()).metadata.at("completed_updates"), "4");
}

// A run killed after its last checkpoint has appended rows the resumed run writes again,
// the last one perhaps torn mid-line (seen: --resume refused such an episodes.csv, and would
// have kept the rows twice). Resuming cuts them back: the files end as if never killed.
TEST_F(Checkpoint, AResumeAfterAKillDropsTheRowsWrittenSinceTheCheckpoint) {
  const auto run = [&](const std::string& name, bool killed) {
    RunOptions options;
    options.out_dir = dir_.path() / name;
    options.checkpoint_every = 256;
    run_training(config(512), options);
    if (killed) {
      for (const char* csv : {"metrics.csv", "episodes.csv"}) {
        std::ofstream(options.out_dir / csv, std::ios::app) << "600,1,12.5,30,goal,0\n601,2,9";
      }
    }
    options.resume = true;
    run_training(config(1024), options);
    return options.out_dir;
  };
  // metrics.csv without its last three columns, the wall times of each update.
  const auto without_times = [](const std::filesystem::path& csv) {
    std::ifstream f(csv);
    std::string line, out;
    while (std::getline(f, line)) {
      for (int i = 0; i < 3; ++i) line.erase(line.rfind(','));
      out += line + "\n";
    }
    return out;
  };
  const auto clean = run("clean", false), killed = run("killed", true);
  EXPECT_EQ(test::read_bytes(killed / "episodes.csv"), test::read_bytes(clean / "episodes.csv"));
  EXPECT_EQ(without_times(killed / "metrics.csv"), without_times(clean / "metrics.csv"));
}

TEST_F(Checkpoint, AResumeRefusesACsvShorterThanAtTheCheckpointNamingIt) {
  RunOptions options;
  options.out_dir = dir_.path() / "run";
  options.checkpoint_every = 256;
  run_training(config(512), options);
  const auto episodes = options.out_dir / "episodes.csv";
  const auto size = std::filesystem::file_size(episodes);
  std::filesystem::resize_file(episodes, size - 10);
  options.resume = true;
  try {
    run_training(config(1024), options);
    FAIL() << "resumed with rows lost from episodes.csv";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--resume: '" + episodes.string() + "' has " +
                                         std::to_string(size - 10) + " bytes, fewer than the " +
                                         std::to_string(size) +
                                         " it had at the checkpoint: rows were lost since");
  }
  EXPECT_EQ(std::filesystem::file_size(episodes), size - 10);  // left as it was
}

TEST_F(Checkpoint, ACheckpointRecordingEveryLearnersSectionStillResumes) {
  RunOptions options;
  options.out_dir = dir_.path() / "run";
  options.checkpoint_every = 256;
  run_training(config(512), options);
  // Checkpoints written before to_json kept only the training learner's section carry
  // the dqn and sac sections too.
  const auto ckpt = (options.out_dir / "checkpoint.safetensors").string();
  auto file = nn::load_safetensors(ckpt);
  auto recorded = nlohmann::json::parse(file.metadata.at("training_config"));
  ASSERT_FALSE(recorded.contains("dqn"));
  recorded["dqn"] = {{"n_envs", 4}};
  recorded["sac"] = {{"n_envs", 4}};
  file.metadata["training_config"] = recorded.dump();
  file.metadata.erase("format");
  file.metadata.erase("format_version");
  nn::save_safetensors(ckpt, file.tensors, file.metadata);
  options.resume = true;
  EXPECT_EQ(run_training(config(1024), options).summary.at("resumed_at_step").get<long long>(), 512);
}

TEST_F(Checkpoint, RefusesAnotherConfigNamingTheKeyAndACheckpointCutShort) {
  RunOptions options;
  options.out_dir = dir_.path() / "run";
  options.checkpoint_every = 256;
  run_training(config(256), options);
  options.resume = true;
  try {
    run_training(config(512, "paper"), options);
    FAIL() << "resumed from another config";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"observation\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("checkpoint.safetensors"), std::string::npos) << e.what();
  }
  // A truncated optimiser file: the model-file reader names it.
  const auto opt = options.out_dir / "checkpoint.safetensors.optimizer";
  std::filesystem::resize_file(opt, std::filesystem::file_size(opt) / 2);
  EXPECT_THROW(run_training(config(512), options), nn::ModelFileError);
  // No checkpoint at all.
  RunOptions fresh;
  fresh.out_dir = dir_.path() / "empty";
  fresh.resume = true;
  std::filesystem::create_directories(fresh.out_dir);
  EXPECT_THROW(run_training(config(512), fresh), std::runtime_error);
}

// std::filesystem::exists threw filesystem_error for a --resume folder that fits PATH_MAX
// (4096 bytes with its end) when its checkpoint's path does not: the run died naming no option.
TEST_F(Checkpoint, AResumeCheckpointPathTooLongForTheFileSystemIsAnErrorNamingIt) {
  // 4073 bytes: DIR/.usv_train_write_test (the write probe) is 4095, within PATH_MAX;
  // DIR/checkpoint.safetensors is 4096.
  std::string dir = dir_.path().string();
  while (4073 - dir.size() > 201) dir += "/" + std::string(100, 'd');
  dir += "/" + std::string(4073 - dir.size() - 1, 'd');
  RunOptions options;
  options.out_dir = dir;
  options.resume = true;
  try {
    run_training(config(512), options);
    FAIL() << "resumed from a checkpoint path of 4096 bytes";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--resume: the checkpoint '" + dir +
                                         "/checkpoint.safetensors' cannot be looked up: File "
                                         "name too long");
  }
}

TEST_F(Checkpoint, InitFromOnAChartOfAnotherSizeKeepsTheModelsObservation) {
  RunOptions first;
  first.out_dir = dir_.path() / "first";
  const auto model = run_training(config(256), first).model_path;
  // The paper's Experiment 3: continued training on a new chart, here a wider one.
  TempDir other;
  const auto wide = test::write_chart(other, "wide",
                                      {"............", "............", "....##......",
                                       "....##......", "............", "............"});
  test::write_scenario(other, wide.filename().string());
  TrainConfig fine = load_train_config(other.write("train.yaml", test::small_train_yaml(256)));
  fine.init_from = model;
  RunOptions second;
  second.out_dir = other.path() / "run";
  const auto result = run_training(fine, second);
  const auto theirs = model_observation_spec(model);
  EXPECT_EQ(model_observation_spec(result.model_path), theirs);
  EXPECT_EQ(theirs.chart_width, 8);  // the first chart's, not the wide one's 12
}

TEST_F(Checkpoint, InitFromStartsFromTheModelsNetworksAndRefusesAnotherObservation) {
  RunOptions first;
  first.out_dir = dir_.path() / "first";
  const auto model = run_training(config(256), first).model_path;

  // The learner's networks before training are the model's, tensor for tensor.
  TrainConfig fine = config(256);
  fine.init_from = model;
  const TrainingCharts charts = training_charts(fine);
  auto learner = make_learner(fine, charts);
  learner->init_from(model.string());
  const auto stored = nn::load_safetensors(model.string());
  for (const auto& [name, net] : learner->networks()) {
    const nn::Network loaded = nn::load_network(stored, name);
    const auto ours = net->parameters();
    const auto theirs = loaded.parameters();
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t i = 0; i < ours.size(); ++i)
      EXPECT_TRUE(*ours[i].value == *theirs[i].value) << name << " parameter " << i;
  }
  // A run from the model trains on and records where it started.
  RunOptions second;
  second.out_dir = dir_.path() / "second";
  const auto result = run_training(fine, second);
  const auto recorded = nlohmann::json::parse(
      nn::load_safetensors(result.model_path.string()).metadata.at("training_config"));
  EXPECT_EQ(recorded.at("init_from").get<std::string>(), model.string());

  // A model of another observation is refused, naming the file.
  TrainConfig other = config(256, "paper");
  other.init_from = model;
  RunOptions third;
  third.out_dir = dir_.path() / "third";
  try {
    run_training(other, third);
    ADD_FAILURE() << "no error for a model of another observation";
  } catch (const nn::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(model.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("observation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace usv::rl
