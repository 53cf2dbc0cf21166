// Seeded training runs on an 8x8 chart: PPO must learn to reach the goal round a wall,
// and the same seed must give the same bytes, with one thread or two.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>

#include "rl_test_support.hpp"
#include "usv/chart_io/chart_loader.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/nn/safetensors.hpp"
#include "usv/rl/policy_planner.hpp"
#include "usv/rl/summary.hpp"
#include "usv/rl/training_run.hpp"

namespace usv::rl {
namespace {

using test::TempDir;

class SmallRun : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto chart = test::write_small_chart(dir_);
    test::write_scenario(dir_, chart.filename().string());
  }
  TrainConfig config(long long steps, int threads = 2, const std::string& mode = "egocentric",
                     const std::string& sensing = "true") {
    return load_train_config(
        dir_.write("train.yaml", test::small_train_yaml(steps, mode, sensing, threads)));
  }
  RunOptions out_only(const std::string& name = "out") const {
    RunOptions o;
    o.out_dir = dir_.path() / name;
    return o;
  }
  TempDir dir_;
};

TEST_F(SmallRun, PpoLearnsToReachTheGoalRoundAWall) {
  const auto result = run_training(config(25000), out_only());
  EXPECT_GE(result.summary["final_success_rate"].get<double>(), 0.9) << result.summary.dump(2);

  // The trained actor, run deterministically as a planner, reaches the goal too.
  const auto scenario = scenario::load_scenario(dir_.path() / "scenario.yaml");
  const auto chart = chart_io::load_chart(scenario.chart_path);
  PolicyPlanner planner(result.model_path.string(), true, 1);
  eval::EvaluationOptions options;
  options.episodes = 1;
  const auto report = eval::run_evaluation(std::make_shared<const core::Grid>(chart.grid),
                                           chart.name, scenario, planner, options);
  EXPECT_EQ(report.episodes[0].outcome, core::Outcome::kGoal);
}

TEST_F(SmallRun, TrainsOnSeveralChartsAndReportsEachOne) {
  // A second chart with the wall elsewhere; the scenario lists both.
  test::write_chart(dir_, "mirrored",
                    {"........", "........", "......#.", "......#.", "......#.", "........",
                     "........", "........"});
  dir_.write("scenario.yaml",
             "charts: [small.yaml, mirrored.yaml]\nstep_limit: 40\nradar: {range_m: 150}\n"
             "start_goal: {mode: random, min_separation_m: 300}\n");
  const auto result = run_training(config(2048), out_only());
  const auto& charts = result.summary["charts"];
  ASSERT_EQ(charts.size(), 2u) << result.summary.dump(2);
  EXPECT_NE(charts[0]["chart"].get<std::string>().find("small.yaml"), std::string::npos);
  EXPECT_NE(charts[1]["chart"].get<std::string>().find("mirrored.yaml"), std::string::npos);
  const long long a = charts[0]["episodes"], b = charts[1]["episodes"];
  EXPECT_GT(a, 10);
  EXPECT_LE(std::llabs(a - b), 4) << "episodes are dealt to the charts in turn";
  const auto csv = test::read_bytes(dir_.path() / "out" / "episodes.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "end_step,env,return,length,outcome,chart");
  EXPECT_NE(csv.find(",1\n"), std::string::npos);
}

TEST_F(SmallRun, RefusesChartsOfAnotherSizeForThePaperObservation) {
  test::write_chart(dir_, "wide", {"..........", "..........", "..........", ".........."});
  dir_.write("scenario.yaml", "charts: [small.yaml, wide.yaml]\nstep_limit: 40\nradar: {range_m: 150}\n");
  try {
    run_training(config(600, 2, "paper"), out_only());
    FAIL() << "no error";
  } catch (const ObservationSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("wide.yaml: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("egocentric"), std::string::npos) << e.what();
  }
}

TEST_F(SmallRun, WritesEveryOutputFile) {
  run_training(config(600), out_only());
  for (const char* f :
       {"model.safetensors", "metrics.csv", "episodes.csv", "curve.png", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_.path() / "out" / f)) << f;
  }
  const auto metrics = test::read_bytes(dir_.path() / "out" / "metrics.csv");
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')),
            "update,global_step,actor_lr,critic_lr,policy_loss,value_loss,entropy,approx_kl,"
            "clip_frac,explained_var,actor_grad_norm,critic_grad_norm,rollout_s,update_s,"
            "steps_per_s");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'),
            1 + 3);  // 600 steps: 3 batches of 256
}

TEST_F(SmallRun, SameSeedGivesIdenticalModelAndMetricsWithOneThreadOrTwo) {
  // metrics.csv holds timings in its last three columns; every other column must agree.
  auto strip_times = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      for (int k = 0; k < 3; ++k) line = line.substr(0, line.rfind(','));
      out += line + "\n";
    }
    return out;
  };
  run_training(config(1024, 2), out_only("two_a"));
  run_training(config(1024, 2), out_only("two_b"));
  run_training(config(1024, 1), out_only("one"));
  const auto two_a = dir_.path() / "two_a";
  for (const auto& other : {dir_.path() / "two_b", dir_.path() / "one"}) {
    EXPECT_EQ(test::read_bytes(two_a / "episodes.csv"), test::read_bytes(other / "episodes.csv"))
        << other;
    EXPECT_EQ(strip_times(test::read_bytes(two_a / "metrics.csv")),
              strip_times(test::read_bytes(other / "metrics.csv")))
        << other;
  }
  EXPECT_EQ(test::read_bytes(two_a / "model.safetensors"),
            test::read_bytes(dir_.path() / "two_b" / "model.safetensors"));
  // The 1-thread model's header records threads: 1; its tensors must match bit for bit.
  const auto a = nn::load_safetensors((two_a / "model.safetensors").string());
  const auto one = nn::load_safetensors((dir_.path() / "one" / "model.safetensors").string());
  ASSERT_EQ(a.tensors.size(), one.tensors.size());
  for (const auto& [name, tensor] : a.tensors) {
    ASSERT_TRUE(one.tensors.count(name)) << name;
    EXPECT_EQ(tensor.shape, one.tensors.at(name).shape) << name;
    EXPECT_TRUE(tensor.values == one.tensors.at(name).values) << name << " differs";
  }
}

TEST_F(SmallRun, ImitationOfTheOracleIsLearnedAndLogged) {
  // With ppo.imitation_coef, metrics.csv gains the imitation loss and how often the
  // policy's most probable move is one of the oracle's. PPO alone learns some of the
  // oracle's moves too (it learns to reach the goal), so the yardstick is the same run
  // with a weight too small to matter.
  auto last_row = [&](double coef, const std::string& name) {
    std::string yaml = test::small_train_yaml(8192);
    yaml.replace(yaml.find("critic_lr: 0.001}"), 17,
                 "critic_lr: 0.001, imitation_coef: " + std::to_string(coef) + "}");
    run_training(load_train_config(dir_.write("train.yaml", yaml)), out_only(name));
    std::istringstream csv(test::read_bytes(dir_.path() / name / "metrics.csv"));
    std::string header, line, last;
    std::getline(csv, header);
    while (std::getline(csv, line)) last = line;
    std::map<std::string, double> row;
    std::istringstream h(header), r(last);
    for (std::string key, value; std::getline(h, key, ',') && std::getline(r, value, ',');)
      row[key] = std::stod(value);
    return row;
  };
  const auto imitating = last_row(1.0, "imitating");
  const auto barely = last_row(1e-6, "barely");
  ASSERT_TRUE(imitating.count("oracle_agreement") && imitating.count("imitation_loss"));
  EXPECT_GT(imitating.at("oracle_agreement"), barely.at("oracle_agreement"));
  EXPECT_GT(imitating.at("oracle_agreement"), 0.8);
  EXPECT_LT(imitating.at("imitation_loss"), barely.at("imitation_loss"));
  // This observation has no route channel to compare with the oracle.
  EXPECT_EQ(imitating.at("route_oracle_agreement"), 0.0);
  // Without it, no such columns.
  run_training(config(512), out_only("plain"));
  EXPECT_EQ(test::read_bytes(dir_.path() / "plain" / "metrics.csv").find("oracle_agreement"),
            std::string::npos);
}

TEST_F(SmallRun, VanillaPpoTrainsWithoutAnImage) {
  const auto result =
      run_training(config(512, 2, "paper", "false"), out_only());
  EXPECT_EQ(result.summary["observation_spec"]["image"], nullptr);
  PolicyPlanner planner(result.model_path.string(), true, 1);
  EXPECT_FALSE(planner.spec().sensing);
}

TEST(Convergence, IsTheFirstEpisodeAfterWhichTheMovingAverageStaysInTheBand) {
  // Window 1: the MA is the return itself. Range 0..10, band 1; final 10.
  std::vector<EpisodeStats> e;
  const std::vector<double> returns{0, 5, 9.5, 3, 9.2, 10, 9.8, 10};
  for (std::size_t i = 0; i < returns.size(); ++i)
    e.push_back({0, static_cast<long long>(100 * (i + 1)), returns[i], 1, core::Outcome::kGoal});
  EXPECT_EQ(convergence_step(e, 1, 0.1), 500);  // episode 4 (9.2), after the dip to 3
  EXPECT_EQ(convergence_step({}, 1, 0.1), -1);
}

TEST(Convergence, MovingAverageUsesFewerValuesAtTheStart) {
  const auto ma = moving_average({2, 4, 6, 8}, 2);
  EXPECT_EQ(ma, (std::vector<double>{2, 3, 5, 7}));
}

}  // namespace
}  // namespace usv::rl

namespace usv::rl {
namespace {

TEST_F(SmallRun, ExperimentWritesATableRowPerRunAndCombinedCurves) {
  dir_.write("ego.yaml", test::small_train_yaml(512));
  dir_.write("vanilla.yaml", test::small_train_yaml(512, "paper", "false"));
  const auto file = dir_.write(
      "exp.yaml",
      "runs:\n  - {name: CNN-PPO, config: ego.yaml}\n  - {name: PPO, config: vanilla.yaml}\n"
      "seeds: [1, 2]\n");
  const auto table = run_experiment(load_experiment(file), out_only("exp"));
  EXPECT_NE(table.find("| CNN-PPO | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| PPO | 2 |"), std::string::npos) << table;
  for (const char* f :
       {"results.md", "curves.png", "CNN-PPO_seed1/summary.json", "PPO_seed2/model.safetensors"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_.path() / "exp" / f)) << f;
  }
}

TEST_F(SmallRun, ExperimentRejectsAnEmptyRunList) {
  const auto file = dir_.write("exp.yaml", "runs: []\n");
  EXPECT_THROW(load_experiment(file), config::ConfigError);
}

}  // namespace
}  // namespace usv::rl
