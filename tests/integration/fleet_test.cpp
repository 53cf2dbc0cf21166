// Several vessels in one domain: the shipped config/launch/fleet.yaml (simulator-planner
// pairs in the namespaces /usv1 ... /usv8, one chart, one logger) launched as real processes.
// Every episode of every vessel must be logged exactly once, under its vessel, and each
// vessel's episodes must be those of a one-vessel run of its seed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/temp_dir.hpp"
#include "support/test_domain.hpp"
#include "usv/eval/episode_record.hpp"

namespace {

const std::string kBin = USV_BIN_DIR;
const std::string kShare = USV_SOURCE_DIR;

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

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// fleet.yaml cut down to its first `vessels` pairs: the chart, the logger (reading only
// those vessels) and planner1..N, simulator1..N exactly as shipped.
std::filesystem::path first_vessels_of_fleet(const usv::testing::TempDir& dir, int vessels) {
  YAML::Node doc = YAML::LoadFile(kShare + "/config/launch/fleet.yaml");
  YAML::Node kept(YAML::NodeType::Sequence);
  std::string list;
  for (int k = 1; k <= vessels; ++k) list += (k > 1 ? ",/usv" : "/usv") + std::to_string(k);
  for (YAML::Node node : doc["nodes"]) {
    const auto name = node["name"].as<std::string>();
    const auto digits = name.find_first_of("0123456789");
    if (digits != std::string::npos && std::stoi(name.substr(digits)) > vessels) continue;
    if (name == "logger") {
      for (std::size_t i = 0; i + 1 < node["args"].size(); ++i) {
        YAML::Node args = node["args"];
        if (args[i].as<std::string>() == "--vessels") args[i + 1] = list;
      }
    }
    kept.push_back(node);
  }
  doc["nodes"] = kept;
  YAML::Emitter out;
  out << doc;
  return dir.write("fleet_" + std::to_string(vessels) + ".yaml", out.c_str());
}

// `usv eval` of a seed: the episodes a one-vessel run of it has (the Graph tests pin the
// one-vessel DDS graph to it cell for cell).
std::vector<usv::eval::EpisodeRecord> in_process(const usv::testing::TempDir& dir, int episodes,
                                                 int seed) {
  const auto json = dir.path() / ("eval_" + std::to_string(seed) + ".json");
  EXPECT_EQ(run(kBin + "/usv eval --planner astar --quiet --episodes " + std::to_string(episodes) +
                " --seed " + std::to_string(seed) + " --json " + json.string()),
            0);
  std::vector<usv::eval::EpisodeRecord> out;
  const auto report = read_json(json);  // held: a loop over a temporary's member would dangle
  for (const auto& e : report["episodes"]) out.push_back(usv::eval::episode_from_json(e));
  return out;
}

void expect_same_episodes(const std::vector<usv::eval::EpisodeRecord>& got,
                          const std::vector<usv::eval::EpisodeRecord>& want,
                          const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const auto& a = got[i];
    const auto& b = want[i];
    EXPECT_EQ(a.index, b.index) << what;
    EXPECT_EQ(a.start, b.start) << what << " episode " << i;
    EXPECT_EQ(a.goal, b.goal) << what << " episode " << i;
    EXPECT_EQ(a.outcome, b.outcome) << what << " episode " << i;
    EXPECT_EQ(a.steps, b.steps) << what << " episode " << i;
    EXPECT_EQ(a.path, b.path) << what << " episode " << i;
    EXPECT_DOUBLE_EQ(a.episode_return, b.episode_return) << what << " episode " << i;
    EXPECT_DOUBLE_EQ(a.path_length_m, b.path_length_m) << what << " episode " << i;
    EXPECT_DOUBLE_EQ(a.optimal_length_m, b.optimal_length_m) << what << " episode " << i;
  }
}

// Launches `file` with `episodes` per vessel, then checks the logger's files vessel by vessel.
// Returns the vessels' episodes by namespace. `env` ("VAR=value ...") goes before the launcher.
std::map<std::string, std::vector<usv::eval::EpisodeRecord>> run_fleet(
    const usv::testing::TempDir& dir, const std::filesystem::path& file, int vessels, int episodes,
    int domain_key, const std::string& env = "") {
  std::string out;
  const auto live = dir.path() / "live";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run("env " + env + " timeout 500 " + kBin + "/usv launch " + file.string() +
                         " --domain " + std::to_string(usv::testing::claim_domain(domain_key)) +
                         " --out " + live.string() + " episodes:=" + std::to_string(episodes),
                     &out);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%d vessels x %d episodes: %.1f s\n", vessels, episodes, seconds);
  EXPECT_EQ(rc, 0) << out;
  std::map<std::string, std::vector<usv::eval::EpisodeRecord>> by_vessel;
  std::set<std::pair<std::string, int>> seen;
  const auto json = read_json(live / "episodes.json");
  for (const auto& e : json["episodes"]) {
    auto r = usv::eval::episode_from_json(e);
    EXPECT_TRUE(seen.insert({r.vessel, r.index}).second)
        << r.vessel << " episode " << r.index << " logged twice\n"
        << out;
    by_vessel[r.vessel].push_back(r);
  }
  EXPECT_EQ(json["episodes"].size(), static_cast<std::size_t>(vessels * episodes)) << out;
  EXPECT_EQ(by_vessel.size(), static_cast<std::size_t>(vessels)) << out;
  for (auto& [vessel, records] : by_vessel) {
    std::sort(records.begin(), records.end(),
              [](const auto& a, const auto& b) { return a.index < b.index; });
  }
  // episodes.csv: a header naming the vessel column and one row per episode.
  std::istringstream csv(read_text(live / "episodes.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("vessel,episode,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) rows += line.rfind("/usv", 0) == 0;
  EXPECT_EQ(rows, vessels * episodes);
  // One /rosout log with every vessel's nodes under ROS 2's logger names.
  const std::string log = read_text(live / "log.txt");
  for (int k = 1; k <= vessels; ++k) {
    for (const std::string node : {"radar_simulator", "planner"}) {
      const std::string name = "[usv" + std::to_string(k) + "." + node + "]";
      EXPECT_NE(log.find(name), std::string::npos) << name << " missing from log.txt:\n"
                                                   << log << "\nusv launch said:\n"
                                                   << out;
    }
  }
  return by_vessel;
}

// Each of the first `vessels` namespaces logged the episodes `usv eval` runs for its seed.
void expect_each_vessel_as_eval(
    const usv::testing::TempDir& dir,
    const std::map<std::string, std::vector<usv::eval::EpisodeRecord>>& by_vessel, int vessels,
    int episodes) {
  for (int k = 1; k <= vessels; ++k) {
    const std::string ns = "/usv" + std::to_string(k);
    ASSERT_TRUE(by_vessel.count(ns)) << ns;
    expect_same_episodes(by_vessel.at(ns), in_process(dir, episodes, k), ns + " against usv eval");
  }
}

// A keystore in `dir` with the four nodes' enclaves, and the environment that makes every node
// of a launch use it (Enforce).
std::string secured_environment(const usv::testing::TempDir& dir) {
  const auto ks = dir.path() / "keystore";
  EXPECT_EQ(run(kBin + "/usv security create-keystore " + ks.string()), 0);
  EXPECT_EQ(run(kBin + "/usv security create-enclave " + ks.string() +
                " /usv/chart_node /usv/radar_sim_node /usv/planner_node /usv/logger_node"),
            0);
  return "ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce ROS_SECURITY_KEYSTORE=" +
         ks.string();
}

}  // namespace

// Two vessels of fleet.yaml: each logged in full under its namespace, each equal to `usv eval`
// of its seed, and /usv2 equal to a real one-vessel graph (demo.yaml, default namespace) of
// seed 2: the namespaces change which topics carry a vessel, nothing of what it does.
TEST(Fleet, TwoVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds) {
  usv::testing::TempDir dir;
  const int episodes = 3;
  const auto by_vessel = run_fleet(dir, first_vessels_of_fleet(dir, 2), 2, episodes, 1);
  ASSERT_NO_FATAL_FAILURE(expect_each_vessel_as_eval(dir, by_vessel, 2, episodes));
  std::string out;
  ASSERT_EQ(
      run("timeout 120 " + kBin + "/usv launch " + kShare + "/config/launch/demo.yaml --domain " +
              std::to_string(usv::testing::claim_domain(2)) + " --out " +
              (dir.path() / "one").string() + " episodes:=" + std::to_string(episodes) +
              " seed:=2 planner:=" + kShare + "/config/planners/astar.yaml",
          &out),
      0)
      << out;
  std::vector<usv::eval::EpisodeRecord> one;
  const auto one_report = read_json(dir.path() / "one" / "episodes.json");
  for (const auto& e : one_report["episodes"]) {
    one.push_back(usv::eval::episode_from_json(e));
    EXPECT_EQ(one.back().vessel, "");  // one vessel: the layout it always had
  }
  expect_same_episodes(by_vessel.at("/usv2"), one, "/usv2 against a one-vessel graph");
}

// The same two vessels under DDS Security (Enforce, each node in its executable's enclave, the
// two planners sharing /usv/planner_node, ...): 6 secured participants must all authenticate
// each other, which Fast DDS 2.9 alone did not always do (common/dds/src/
// fastdds_security_match_lock.cpp).
TEST(Fleet, TwoSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds) {
  usv::testing::TempDir dir;
  const int episodes = 3;
  const auto by_vessel =
      run_fleet(dir, first_vessels_of_fleet(dir, 2), 2, episodes, 4, secured_environment(dir));
  ASSERT_NO_FATAL_FAILURE(expect_each_vessel_as_eval(dir, by_vessel, 2, episodes));
}

// The whole fleet.yaml secured: 18 participants. Without the match lock one such run timed out
// with 21 of its 24 episodes (README "Why the secured graph stalled").
TEST(Fleet, EightSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds) {
  usv::testing::TempDir dir;
  const int episodes = 3;
  const auto by_vessel = run_fleet(dir, kShare + "/config/launch/fleet.yaml", 8, episodes, 5,
                                   secured_environment(dir));
  ASSERT_NO_FATAL_FAILURE(expect_each_vessel_as_eval(dir, by_vessel, 8, episodes));
}

// The whole fleet.yaml: 8 pairs, 18 processes, in one domain.
TEST(Fleet, EightVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds) {
  usv::testing::TempDir dir;
  const int episodes = 3;
  const auto by_vessel = run_fleet(dir, kShare + "/config/launch/fleet.yaml", 8, episodes, 3);
  ASSERT_NO_FATAL_FAILURE(expect_each_vessel_as_eval(dir, by_vessel, 8, episodes));
}
