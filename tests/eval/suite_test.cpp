#include "usv/eval/suite.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/temp_dir.hpp"
#include "usv/config/config_node.hpp"
#include "usv/eval/episode_record.hpp"

namespace usv::eval {
namespace {

using usv::testing::TempDir;

const std::string kGood =
    "episodes: 10\nseed: 2\nscenarios: [a.yaml]\nknowledge: [{mode: known}, {mode: unknown}]\n"
    "planners: {astar: astar.yaml, greedy: greedy.yaml}\npicture: greedy\n";

TEST(SuiteConfig, ReadsPlannersInFileOrderAndResolvesPathsAgainstTheFile) {
  TempDir dir;
  const auto c = load_suite_config(dir.write("suite.yaml", kGood));
  EXPECT_EQ(c.episodes, 10);
  EXPECT_EQ(c.seed, 2u);
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[0].name, "astar");
  EXPECT_EQ(c.planners[1].config, dir.path() / "greedy.yaml");
  EXPECT_EQ(c.scenarios[0], dir.path() / "a.yaml");
  EXPECT_EQ(c.knowledge.size(), 2u);
  EXPECT_EQ(c.picture, "greedy");
}

TEST(SuiteConfig, NamesTheFileAndKeyOfEveryBadSetting) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"episodes: 0\nscenarios: [a.yaml]\nknowledge: [{mode: known}]\nplanners: {a: a.yaml}\n",
       "episodes"},
      {"scenarios: []\nknowledge: [{mode: known}]\nplanners: {a: a.yaml}\n", "scenarios"},
      {"scenarios: [a.yaml]\nknowledge: [{mode: maybe}]\nplanners: {a: a.yaml}\n", "mode"},
      {"scenarios: [a.yaml]\nknowledge: [{mode: known}]\nplanners: {}\n", "planners"},
      {"scenarios: [a.yaml]\nknowledge: [{mode: known}]\nplanners: {a: a.yaml}\npicture: b\n",
       "picture"},
      {"scenarios: [a.yaml]\nknowledge: [{mode: known}]\nplanners: {a: a.yaml}\nbaseline: b\n",
       "baseline"},
      {"scenarios: [a.yaml]\nknowledge: [{mode: known}]\nplanners: {a: a.yaml}\nplaners: 1\n",
       "planers"},
      {"- just a list\n", "mapping"},
  };
  for (const auto& [yaml, key] : cases) {
    TempDir dir;
    try {
      load_suite_config(dir.write("suite.yaml", yaml));
      ADD_FAILURE() << "no error for\n" << yaml;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("suite.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(SuiteMarkdown, PoolsEpisodesOverChartsPerModeAndPlanner) {
  auto row = [](const std::string& chart, const std::string& mode, const std::string& planner,
                int episodes, int goals, double ratio) {
    SuiteRow r;
    r.chart = chart;
    r.knowledge = mode;
    r.planner = planner;
    r.summary.episodes = episodes;
    r.summary.goals = goals;
    r.summary.success_rate = static_cast<double>(goals) / episodes;
    r.summary.mean_path_length_ratio = ratio;
    r.summary.ratio_episodes = goals;
    r.summary.spl = goals == episodes ? 0.9 : 0.4;
    r.summary.spl_episodes = episodes;
    return r;
  };
  std::vector<SuiteRow> rows = {row("a", "known", "x", 10, 10, 1.0),
                                row("b", "known", "x", 10, 5, 1.3)};
  rows[0].decision_us_mean = 2.0;
  rows[1].decision_us_mean = 4.0;
  rows[0].decision_us_p99 = 9.0;
  rows[1].decision_us_p99 = 5.0;
  rows[0].after_action_us_p99 = 3.0;  // the work once a move is out, its own column
  rows[1].after_action_us_p99 = 7.5;
  const auto md = suite_markdown(rows);
  EXPECT_NE(md.find("| 3.0 / 9.0 | 7.5 |"), std::string::npos) << md;  // means' mean, p99s' max
  EXPECT_EQ(to_json(rows)[1].at("after_action_us_p99"), 7.5);
  EXPECT_NE(md.find("### knowledge: known"), std::string::npos) << md;
  EXPECT_NE(md.find("| x | 20 | 75.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.100 | 0.650 |"), std::string::npos)
      << md;  // (10 x 1.0 + 5 x 1.3) / 15; SPL (9 + 4) / 20
  EXPECT_NE(md.find("| x | 100 % | 50 % |"), std::string::npos) << md;
  EXPECT_EQ(to_json(rows).size(), 2u);
}

// A pair without an optimum (start and goal in one cell, or no water path on the truth) has
// no path ratio and no SPL: the pooled means are over the episodes that have them, as one
// summary of all the episodes would be.
TEST(SuiteMarkdown, PoolsRatioAndSplOnlyOverTheEpisodesThatHaveAnOptimum) {
  auto episode = [](core::Outcome outcome, double path_m, double optimal_m) {
    EpisodeRecord e;
    e.outcome = outcome;
    e.path_length_m = path_m;
    e.optimal_length_m = optimal_m;
    return e;
  };
  using core::Outcome;
  const std::vector<EpisodeRecord> a = {episode(Outcome::kGoal, 100, 100),
                                        episode(Outcome::kGoal, 0, 0)};
  const std::vector<EpisodeRecord> b = {episode(Outcome::kGoal, 200, 100),
                                        episode(Outcome::kTimeout, 300, 100)};
  std::vector<SuiteRow> rows(2);
  rows[0].chart = "a";
  rows[1].chart = "b";
  for (auto& r : rows) r.knowledge = "known", r.planner = "x";
  rows[0].summary = summarise(a);
  rows[1].summary = summarise(b);
  std::vector<EpisodeRecord> all = a;
  all.insert(all.end(), b.begin(), b.end());
  const Summary pooled = summarise(all);  // ratio (1 + 2) / 2, SPL (1 + 0.5 + 0) / 3
  ASSERT_NEAR(pooled.mean_path_length_ratio, 1.5, 1e-12);
  ASSERT_NEAR(pooled.spl, 0.5, 1e-12);
  const auto md = suite_markdown(rows);
  EXPECT_NE(md.find("| x | 4 | 75.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.500 | 0.500 |"), std::string::npos) << md;
}

// Against a baseline, the pairs of every chart are compared one by one: here x reaches
// what the baseline misses on chart a, and the baseline what x misses on b.
TEST(SuiteMarkdown, ComparesEveryPlannerWithTheBaselinePairByPairOverAllCharts) {
  auto row = [](const std::string& chart, const std::string& planner,
                std::vector<EpisodeResult> results) {
    SuiteRow r;
    r.chart = chart;
    r.knowledge = "unknown";
    r.planner = planner;
    r.summary.episodes = static_cast<int>(results.size());
    r.results = std::move(results);
    return r;
  };
  const std::vector<SuiteRow> rows = {
      row("a", "base", {{true, 1.0, 1.0}, {false, 0}, {false, 0}}),
      row("a", "x", {{true, 1.1, 0.9}, {true, 1.2, 0.8}, {true, 1.3, 0.7}}),
      row("b", "base", {{true, 1.0, 1.0}, {true, 1.0, 1.0}}),
      row("b", "x", {{true, 1.1, 0.9}, {false, 0}})};
  const auto md = suite_markdown(rows, "base");
  EXPECT_NE(md.find("Paired against base"), std::string::npos) << md;
  // 5 pairs, 2 both reached, 2 only x, 1 only base, p = 2 x (1 + 3) / 8 capped at 1; paths
  // +0.1 on both pairs both reached (sd 0: no interval).
  // SPL: -0.1, +0.8, +0.7, -0.1, -1.0 over the 5 pairs, mean +0.060.
  EXPECT_NE(md.find("| x | 5 | 2 | 2 | 1 | 1.000 | +0.100 ± 0.000 | +0.060 ± "), std::string::npos)
      << md;
  const auto paired = md.substr(md.find("Paired against"));
  EXPECT_EQ(paired.find("| base |"), std::string::npos) << md;  // not against itself
  EXPECT_EQ(suite_markdown(rows).find("Paired against"), std::string::npos);

  const auto json = to_json(rows, "base");
  ASSERT_EQ(json.size(), 4u);
  EXPECT_FALSE(json[0].contains("vs_baseline"));
  EXPECT_EQ(json[1]["vs_baseline"]["only_this_reached"], 2);
  EXPECT_EQ(json[1]["vs_baseline"]["only_baseline_reached"], 0);
  EXPECT_NEAR(json[1]["vs_baseline"]["mcnemar_p"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(json[3]["vs_baseline"]["only_baseline_reached"], 1);
  EXPECT_NEAR(json[1]["vs_baseline"]["spl_difference"].get<double>(), (-0.1 + 0.8 + 0.7) / 3,
              1e-12);
  EXPECT_FALSE(to_json(rows)[1].contains("vs_baseline"));
}

// The WGS 84 box of a chart's geo block (the region asked for), if it has one.
struct GeoBox {
  double west, east, south, north;
};
std::optional<GeoBox> geo_box(const std::filesystem::path& chart_yaml) {
  const auto node = config::ConfigNode::load_file(chart_yaml.string());
  if (!node.has("geo")) return std::nullopt;
  const auto geo = node.child("geo");
  return GeoBox{geo.required<double>("west"), geo.required<double>("east"),
                geo.required<double>("south"), geo.required<double>("north")};
}
bool overlap(const GeoBox& a, const GeoBox& b) {
  return a.west < b.east && b.west < a.east && a.south < b.north && b.south < a.north;
}

// The charts a shipped suite (config/suites/FILE) runs on, each with its geo box.
std::vector<std::pair<std::filesystem::path, GeoBox>> suite_charts(const std::string& suite_file) {
  const auto suite =
      load_suite_config(std::string(USV_SOURCE_DIR) + "/config/suites/" + suite_file);
  std::vector<std::pair<std::filesystem::path, GeoBox>> out;
  for (const auto& sc : suite.scenarios) {
    const auto node = config::ConfigNode::load_file(sc);
    const auto chart = node.resolve_path(node.required<std::string>("chart")).lexically_normal();
    const auto box = geo_box(chart);
    if (!box) throw std::runtime_error(chart.string() + " has no geo block");
    out.emplace_back(chart, *box);
  }
  return out;
}

// The held-out suites and the validation suite, each with its number of charts.
const std::pair<const char*, int> kHeldOutSuites[] = {{"zero_shot.yaml", 7},
                                                      {"zero_shot_utm.yaml", 7},
                                                      {"zero_shot_fresh.yaml", 6},
                                                      {"zero_shot_outside.yaml", 4},
                                                      {"zero_shot_fresh2.yaml", 6}};

TEST(SuiteConfig, TheShippedZeroShotSuiteTouchesNoTrainingChartNorItsWaters) {
  // The held-out promise: no chart of the suite is a chart the generalists train on,
  // nor a chart of the same waters under another name. The validation coasts, where
  // settings are chosen, keep the same promise.
  std::vector<std::pair<const char*, int>> suites(std::begin(kHeldOutSuites),
                                                  std::end(kHeldOutSuites));
  suites.emplace_back("validation.yaml", 6);
  for (const auto& [suite_file, charts] : suites) {
    const auto suite = suite_charts(suite_file);
    EXPECT_EQ(static_cast<int>(suite.size()), charts) << suite_file;
    int compared = 0;
    for (const char* training : {"generalist_train.yaml", "generalist_train_wide.yaml"}) {
      const auto train = config::ConfigNode::load_file(std::string(USV_SOURCE_DIR) +
                                                       "/config/scenarios/" + training);
      for (const auto& [chart, held_out] : suite) {
        for (const auto& t : train.elements("charts")) {
          const auto trained = train.resolve_path(t.as<std::string>()).lexically_normal();
          EXPECT_NE(trained, chart) << training << " trains on " << chart;
          const auto box = geo_box(trained);
          ASSERT_TRUE(box) << trained << " has no geo block";
          EXPECT_FALSE(overlap(*box, held_out)) << trained << " covers waters of " << chart;
          ++compared;
        }
      }
    }
    EXPECT_EQ(compared, charts * (4 + 16)) << suite_file;
  }
}

TEST(SuiteConfig, TheValidationCoastsShareNoWatersWithAHeldOutChart) {
  // A setting chosen on the validation coasts must not have seen a held-out coast.
  int compared = 0;
  for (const auto& [chart, box] : suite_charts("validation.yaml")) {
    EXPECT_NE(chart.string().find("/config/charts/validation/"), std::string::npos) << chart;
    for (const auto& [suite_file, charts] : kHeldOutSuites)
      for (const auto& [held_out, held_out_box] : suite_charts(suite_file)) {
        EXPECT_FALSE(overlap(box, held_out_box)) << chart << " covers waters of " << held_out;
        ++compared;
      }
  }
  EXPECT_EQ(compared, 6 * (7 + 7 + 6 + 4 + 6));
}

}  // namespace
}  // namespace usv::eval
