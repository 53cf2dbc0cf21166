// The whole graph as separate processes: chart, simulator, planner and logger over
// Fast DDS, launched by `usv launch`, against `usv eval` in process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "support/test_domain.hpp"
#include "usv/eval/episode_record.hpp"

namespace {

const std::string kBin = USV_BIN_DIR;
const std::string kShare = USV_SOURCE_DIR;

// A domain per test process, so parallel test runs never hear each other.
int test_domain(int offset) { return usv::testing::claim_domain(offset); }

int run(const std::string& cmd, std::string* output = nullptr) {
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(Graph, ReachesEveryGoalAndMatchesInProcessEvaluationCellForCell) {
  usv::testing::TempDir dir;
  const int episodes = 6;
  const int seed = 11;
  std::string out;
  const int rc = run("timeout 120 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --domain " +
                         std::to_string(test_domain(1)) + " --out " + (dir.path() / "live").string() +
                         " episodes:=" + std::to_string(episodes) + " seed:=" + std::to_string(seed) + " planner:=" + kShare +
                         "/config/planners/astar.yaml",
                     &out);
  ASSERT_EQ(rc, 0) << out;
  ASSERT_EQ(run(kBin + "/usv eval --planner astar --quiet --episodes " + std::to_string(episodes) + " --seed " +
                std::to_string(seed) + " --json " + (dir.path() / "eval.json").string() + " --geojson " +
                (dir.path() / "eval.geojson").string() + " --gpx " + (dir.path() / "eval.gpx").string()),
            0);
  const auto live = read_json(dir.path() / "live" / "episodes.json");
  const auto eval = read_json(dir.path() / "eval.json");
  ASSERT_EQ(live["episodes"].size(), static_cast<std::size_t>(episodes)) << out;
  ASSERT_EQ(eval["episodes"].size(), static_cast<std::size_t>(episodes));
  for (int i = 0; i < episodes; ++i) {
    const auto a = usv::eval::episode_from_json(live["episodes"][i]);
    const auto b = usv::eval::episode_from_json(eval["episodes"][i]);
    EXPECT_EQ(a.outcome, usv::core::Outcome::kGoal) << "episode " << i;
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.path, b.path) << "episode " << i;
    EXPECT_DOUBLE_EQ(a.episode_return, b.episode_return);
    EXPECT_DOUBLE_EQ(a.path_length_m, b.path_length_m);
    EXPECT_DOUBLE_EQ(a.optimal_length_m, b.optimal_length_m);
  }
  EXPECT_TRUE(std::filesystem::file_size(dir.path() / "live" / "paths.png") > 1000);
  // paths.png has the margins of lat/lon ticks, from the scenario's geo chart: 78 px left and
  // 30 right of zhoushan's 172 x 84 cells at 6 px, a 24 px title above and 28 px below.
  std::ifstream png(dir.path() / "live" / "paths.png", std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof header);
  const auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  EXPECT_EQ(be32(16), 78 + 172 * 6 + 30);  // IHDR width
  EXPECT_EQ(be32(20), 24 + 84 * 6 + 28);   // IHDR height
  // The logger writes the paths in lat/lon as usv eval does: the same GeoJSON lines and GPX
  // route points, episode for episode.
  const auto live_geo = read_json(dir.path() / "live" / "paths.geojson");
  const auto eval_geo = read_json(dir.path() / "eval.geojson");
  ASSERT_EQ(live_geo["features"].size(), static_cast<std::size_t>(episodes));
  for (int i = 0; i < episodes; ++i)
    EXPECT_EQ(live_geo["features"][i]["geometry"], eval_geo["features"][i]["geometry"]) << "episode " << i;
  const auto route_points = [](const std::filesystem::path& gpx) {
    std::ifstream in(gpx);
    std::string line, points;
    while (std::getline(in, line))
      if (line.find("<rtept ") != std::string::npos) points += line + "\n";
    return points;
  };
  EXPECT_FALSE(route_points(dir.path() / "live" / "paths.gpx").empty());
  EXPECT_EQ(route_points(dir.path() / "live" / "paths.gpx"), route_points(dir.path() / "eval.gpx"));
  std::ifstream log(dir.path() / "live" / "log.txt");
  const std::string log_text((std::istreambuf_iterator<char>(log)), {});
  for (const char* node : {"[chart]", "[radar_simulator]", "[planner]", "[logger]"}) {
    EXPECT_NE(log_text.find(node), std::string::npos) << node << " missing from /rosout log:\n" << log_text;
  }
}

// A logger that joins last still gets every episode with its optimal length: it must
// discover the chart node, which has been up for 1.5 s, and get its latched chart.
// The logger ends the run (--exit-after-last-episode) and waits up to 2 s after the last
// episode for a chart still missing; with Fast DDS's default 3 s announcement period a
// loaded machine often missed that (usv::dds::use_fast_discovery).
TEST(Graph, ALateLoggerStillGetsTheChart) {
  usv::testing::TempDir dir;
  const std::string scenario = kShare + "/config/scenarios/zhoushan_random.yaml";
  dir.write("late_logger.yaml",
            "nodes:\n"
            "  - {name: chart, executable: usv_chart_node, args: [--chart, \"" + kShare +
                "/config/charts/zhoushan.yaml\"], required: false}\n"
            "  - {name: planner, executable: usv_planner_node, args: [--planner-config, \"" + kShare +
                "/config/planners/astar.yaml\", --scenario, \"" + scenario + "\"], required: false}\n"
            "  - {name: logger, executable: bash, args: [-c, 'sleep 1.5 && exec \"$0\" \"$@\"', "
                "\"$(bin)/usv_logger_node\", --out, \"$(out)\", --scenario, \"" + scenario +
                "\", --exit-after-last-episode]}\n"
            "  - {name: simulator, executable: usv_radar_sim_node, required: false, args: [--scenario, \"" +
                scenario + "\", --episodes, \"3\", --seed, \"4\", --wait-for-logger]}\n");
  std::string out;
  ASSERT_EQ(run("timeout 120 " + kBin + "/usv launch " + (dir.path() / "late_logger.yaml").string() +
                    " --domain " + std::to_string(test_domain(4)) + " --out " + (dir.path() / "live").string(),
                &out),
            0)
      << out;
  const auto live = read_json(dir.path() / "live" / "episodes.json");
  ASSERT_EQ(live["episodes"].size(), 3u) << out;
  for (const auto& e : live["episodes"]) {
    EXPECT_GT(usv::eval::episode_from_json(e).optimal_length_m, 0.0) << e.dump() << "\n" << out;
  }
}

// A trained policy is a planner like any other: deterministic, it gives the same
// episodes over DDS as in process, cell for cell.
TEST(Graph, RunsTheShippedPolicyAsInProcessEvaluationDoes) {
  usv::testing::TempDir dir;
  const int episodes = 8;
  const int seed = 4;
  const std::string planner = kShare + "/config/planners/cnn_ppo.yaml";
  std::string out;
  const int rc = run("timeout 120 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --domain " +
                         std::to_string(test_domain(3)) + " --out " + (dir.path() / "live").string() +
                         " episodes:=" + std::to_string(episodes) + " seed:=" + std::to_string(seed) +
                         " planner:=" + planner,
                     &out);
  ASSERT_EQ(rc, 0) << out;
  ASSERT_EQ(run(kBin + "/usv eval --planner-config " + planner + " --quiet --episodes " + std::to_string(episodes) +
                " --seed " + std::to_string(seed) + " --json " + (dir.path() / "eval.json").string()),
            0);
  const auto live = read_json(dir.path() / "live" / "episodes.json");
  const auto eval = read_json(dir.path() / "eval.json");
  ASSERT_EQ(live["episodes"].size(), static_cast<std::size_t>(episodes)) << out;
  int goals = 0;
  for (int i = 0; i < episodes; ++i) {
    const auto a = usv::eval::episode_from_json(live["episodes"][i]);
    const auto b = usv::eval::episode_from_json(eval["episodes"][i]);
    EXPECT_EQ(a.outcome, b.outcome) << "episode " << i;
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.path, b.path) << "episode " << i;
    EXPECT_DOUBLE_EQ(a.episode_return, b.episode_return);
    goals += a.outcome == usv::core::Outcome::kGoal;
  }
  // Trained on one start/goal, the egocentric policy still finds most random goals.
  EXPECT_GE(goals, episodes / 2);
}

TEST(Graph, StopsWithAnErrorWhenThePlannerCannotStart) {
  usv::testing::TempDir dir;
  const auto bad = dir.write("p.yaml", "plugin: teleport\n");
  std::string out;
  const int rc = run("timeout 60 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --grace-ms 500 --domain " +
                         std::to_string(test_domain(2)) + " --out " + (dir.path() / "live").string() +
                         " planner:=" + bad.string(),
                     &out);
  // The planner exits at once; the simulator keeps waiting for one, so the launcher
  // is stopped by timeout or reports the failure: never a success.
  EXPECT_NE(rc, 0) << out;
  EXPECT_NE(out.find("unknown planner type \"teleport\""), std::string::npos) << out;
}

// Partial knowledge: the chart node publishes the believed chart of the scenario's
// knowledge block, the simulator moves on the truth it builds from the same scenario, and
// the logger measures optimal lengths on the truth: the same episodes as `usv eval`.
TEST(Graph, PartialKnowledgeMatchesInProcessEvaluationCellForCell) {
  usv::testing::TempDir dir;
  const int episodes = 3;
  const int seed = 1;
  const std::string scenario = kShare + "/config/scenarios/kornati_partial.yaml";
  std::string out;
  const int rc = run("timeout 120 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --domain " +
                         std::to_string(test_domain(5)) + " --out " + (dir.path() / "live").string() +
                         " episodes:=" + std::to_string(episodes) + " seed:=" + std::to_string(seed) +
                         " scenario:=" + scenario + " planner:=" + kShare + "/config/planners/dstar_lite.yaml",
                     &out);
  ASSERT_EQ(rc, 0) << out;
  ASSERT_EQ(run(kBin + "/usv eval --scenario " + scenario + " --planner dstar_lite --quiet --episodes " +
                std::to_string(episodes) + " --seed " + std::to_string(seed) + " --json " +
                (dir.path() / "eval.json").string()),
            0);
  const auto live = read_json(dir.path() / "live" / "episodes.json");
  const auto eval = read_json(dir.path() / "eval.json");
  EXPECT_EQ(live["knowledge"], "partial");
  EXPECT_EQ(eval["knowledge"], "partial");
  ASSERT_EQ(live["episodes"].size(), static_cast<std::size_t>(episodes)) << out;
  ASSERT_EQ(eval["episodes"].size(), static_cast<std::size_t>(episodes));
  for (int i = 0; i < episodes; ++i) {
    const auto a = usv::eval::episode_from_json(live["episodes"][i]);
    const auto b = usv::eval::episode_from_json(eval["episodes"][i]);
    EXPECT_EQ(a.start, b.start) << "episode " << i;
    EXPECT_EQ(a.goal, b.goal) << "episode " << i;
    EXPECT_EQ(a.outcome, b.outcome) << "episode " << i;
    EXPECT_EQ(a.steps, b.steps) << "episode " << i;
    EXPECT_EQ(a.path, b.path) << "episode " << i;
    EXPECT_DOUBLE_EQ(a.episode_return, b.episode_return) << "episode " << i;
    EXPECT_DOUBLE_EQ(a.path_length_m, b.path_length_m) << "episode " << i;
    EXPECT_DOUBLE_EQ(a.optimal_length_m, b.optimal_length_m) << "episode " << i;
  }
  EXPECT_NE(out.find("published on /usv/chart: partial chart of"), std::string::npos) << out;
  EXPECT_NE(out.find("the USV moves on the true chart"), std::string::npos) << out;
}

// A planner that cannot plan says why, and the logger records it as `usv eval` does: A*
// on a chart where every cell is unknown finds the start unknown in every episode.
TEST(Graph, RecordsWhyAPlanFailedAsInProcessEvaluationDoes) {
  usv::testing::TempDir dir;
  const int episodes = 2;
  const std::string scenario = kShare + "/config/scenarios/kornati_unknown.yaml";
  std::string out;
  const int rc = run("timeout 120 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --domain " +
                         std::to_string(test_domain(7)) + " --out " + (dir.path() / "live").string() +
                         " episodes:=" + std::to_string(episodes) + " seed:=1 scenario:=" + scenario +
                         " planner:=" + kShare + "/config/planners/astar.yaml",
                     &out);
  ASSERT_EQ(rc, 0) << out;
  ASSERT_EQ(run(kBin + "/usv eval --scenario " + scenario + " --planner astar --quiet --episodes " +
                std::to_string(episodes) + " --seed 1 --json " + (dir.path() / "eval.json").string()),
            0);
  const auto live = read_json(dir.path() / "live" / "episodes.json");
  const auto eval = read_json(dir.path() / "eval.json");
  ASSERT_EQ(live["episodes"].size(), static_cast<std::size_t>(episodes)) << out;
  for (int i = 0; i < episodes; ++i) {
    const auto a = usv::eval::episode_from_json(live["episodes"][i]);
    const auto b = usv::eval::episode_from_json(eval["episodes"][i]);
    EXPECT_EQ(a.plan_status.code, usv::planning::PlanCode::kStartOccupied) << "episode " << i;
    EXPECT_NE(a.plan_status.message.find("start " + usv::core::to_string(a.start) + " is unknown"),
              std::string::npos)
        << a.plan_status.message;
    EXPECT_EQ(a.plan_status, b.plan_status) << "episode " << i;
    EXPECT_EQ(a.path, b.path) << "episode " << i;
  }
}

// A believed chart that cannot be of the simulator's scenario (another chart's size) is
// an error, not episodes on the wrong chart.
TEST(Graph, SimulatorRefusesABeliefOfAnotherChart) {
  usv::testing::TempDir dir;
  const std::string scenario = kShare + "/config/scenarios/kornati_partial.yaml";
  dir.write("mismatch.yaml",
            "nodes:\n"
            "  - {name: chart, executable: usv_chart_node, required: false, args: [--chart, \"" + kShare +
                "/config/charts/zhoushan.yaml\", --scenario, \"" + kShare +
                "/config/scenarios/zhoushan_random.yaml\"]}\n"
            "  - {name: simulator, executable: usv_radar_sim_node, args: [--scenario, \"" + scenario +
                "\", --episodes, \"1\"]}\n");
  std::string out;
  const int rc = run("timeout 60 " + kBin + "/usv launch " + (dir.path() / "mismatch.yaml").string() +
                         " --grace-ms 500 --domain " + std::to_string(test_domain(6)) + " --out " +
                         (dir.path() / "live").string(),
                     &out);
  EXPECT_NE(rc, 0) << out;
  EXPECT_NE(out.find("is not a belief of the scenario's chart"), std::string::npos) << out;
  EXPECT_NE(out.find("172x84 cells"), std::string::npos) << out;  // zhoushan.yaml's size
}
