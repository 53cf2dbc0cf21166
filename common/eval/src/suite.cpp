#include "usv/eval/suite.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "usv/config/config_node.hpp"
#include "usv/knowledge/knowledge_config.hpp"

namespace usv::eval {

SuiteConfig load_suite_config(const std::filesystem::path& path) {
  const auto node = config::ConfigNode::load_file(path);
  if (!node.is_map()) node.fail("", "a suite must be a mapping (episodes, seed, scenarios, knowledge, planners)");
  node.allow_only({"episodes", "seed", "scenarios", "knowledge", "planners", "picture", "baseline"});
  SuiteConfig c;
  c.file = path.string();
  c.episodes = node.optional<int>("episodes", c.episodes);
  if (c.episodes < 1 || c.episodes > 100000)
    node.fail("episodes", "must be 1..100000, got " + std::to_string(c.episodes));
  c.seed = node.optional<unsigned long long>("seed", c.seed);
  for (const auto& s : node.elements("scenarios")) c.scenarios.push_back(node.resolve_path(s.as<std::string>()));
  if (c.scenarios.empty()) node.fail("scenarios", "must list at least one scenario");
  for (const auto& k : node.elements("knowledge")) c.knowledge.push_back(knowledge::read_knowledge_config(k));
  if (c.knowledge.empty()) node.fail("knowledge", "must list at least one mode ({mode: known})");
  const auto planners = node.child("planners");
  for (const auto& name : planners.keys())
    c.planners.push_back({name, planners.resolve_path(planners.required<std::string>(name))});
  if (c.planners.empty()) node.fail("planners", "must name at least one planner");
  const auto one_of_the_planners = [&](const char* key) {
    const auto name = node.optional<std::string>(key, "");
    if (!name.empty() && std::none_of(c.planners.begin(), c.planners.end(),
                                      [&](const SuitePlanner& p) { return p.name == name; })) {
      node.fail(key, "\"" + name + "\" is not one of the suite's planners");
    }
    return name;
  };
  c.picture = one_of_the_planners("picture");
  c.baseline = one_of_the_planners("baseline");
  return c;
}

SuiteRow make_suite_row(const std::string& planner, const EvalReport& report) {
  return {report.chart,
          report.knowledge,
          planner,
          summarise(report.episodes),
          report.decision_us_mean,
          report.decision_us_p99,
          report.after_action_us_p99,
          episode_results(report.episodes)};
}

namespace {
const SuiteRow* find_row(const std::vector<SuiteRow>& rows, const std::string& chart,
                         const std::string& mode, const std::string& planner) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const SuiteRow& r) {
    return r.chart == chart && r.knowledge == mode && r.planner == planner;
  });
  return it == rows.end() ? nullptr : &*it;
}

nlohmann::json to_json(const PairedComparison& c, const std::string& baseline) {
  return {{"baseline", baseline},
          {"pairs", c.pairs},
          {"both_reached", c.both_reached},
          {"only_this_reached", c.only_first},
          {"only_baseline_reached", c.only_second},
          {"mcnemar_p", c.mcnemar_p},
          {"path_ratio_difference", c.ratio_difference},
          {"path_ratio_difference_ci95", c.ratio_difference_ci95},
          {"spl_difference", c.spl_difference},
          {"spl_difference_ci95", c.spl_difference_ci95}};
}
}  // namespace

nlohmann::json to_json(const std::vector<SuiteRow>& rows, const std::string& baseline) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    const auto& s = r.summary;
    nlohmann::json row = {{"chart", r.chart},
                          {"knowledge", r.knowledge},
                          {"planner", r.planner},
                          {"episodes", s.episodes},
                          {"success_rate", s.success_rate},
                          {"collisions", s.collisions},
                          {"out_of_bounds", s.out_of_bounds},
                          {"timeouts", s.timeouts},
                          {"mean_path_length_ratio", s.mean_path_length_ratio},
                          {"spl", s.spl},
                          {"decision_us_mean", r.decision_us_mean},
                          {"decision_us_p99", r.decision_us_p99},
                          {"after_action_us_p99", r.after_action_us_p99}};
    if (!baseline.empty() && r.planner != baseline) {
      if (const SuiteRow* base = find_row(rows, r.chart, r.knowledge, baseline))
        row["vs_baseline"] = to_json(compare_paired(r.results, base->results), baseline);
    }
    out.push_back(std::move(row));
  }
  return out;
}

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
// So that a difference of -1e-17 reads +0.000, not -0.000.
double rounded_to_thousandths(double v) {
  const double r = std::round(v * 1000.0) / 1000.0;
  return r == 0.0 ? 0.0 : r;
}
// Names in first-seen order.
std::vector<std::string> ordered(const std::vector<SuiteRow>& rows, std::string SuiteRow::*field) {
  std::vector<std::string> out;
  for (const auto& r : rows)
    if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
  return out;
}

// Every other planner against the baseline, its episodes and the baseline's of each chart
// side by side, so episode i is the same pair in both.
void paired_table(std::ostringstream& md, const std::vector<SuiteRow>& rows,
                  const std::string& mode, const std::vector<std::string>& planners,
                  const std::vector<std::string>& charts, const std::string& baseline) {
  md << "Paired against " << baseline << " (the same pairs; McNemar's exact test on the pairs "
     << "only one reached; path difference over the pairs both reached, SPL difference over all "
     << "pairs, 95 % CIs):\n\n"
     << "| planner | pairs | both reached | only it | only " << baseline
     << " | McNemar p | path / optimum minus " << baseline << "'s | SPL minus " << baseline
     << "'s |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : planners) {
    if (p == baseline) continue;
    std::vector<EpisodeResult> mine, theirs;
    for (const auto& c : charts) {
      const SuiteRow* a = find_row(rows, c, mode, p);
      const SuiteRow* b = find_row(rows, c, mode, baseline);
      if (!a || !b || a->results.size() != b->results.size()) continue;
      mine.insert(mine.end(), a->results.begin(), a->results.end());
      theirs.insert(theirs.end(), b->results.begin(), b->results.end());
    }
    if (mine.empty()) continue;
    const auto c = compare_paired(mine, theirs);
    md << "| " << p << " | " << c.pairs << " | " << c.both_reached << " | " << c.only_first << " | "
       << c.only_second << " | "
       << (c.mcnemar_p < 0.001 ? std::string("< 0.001") : fmt("%.3f", c.mcnemar_p)) << " | "
       << (c.both_reached ? fmt("%+.3f", rounded_to_thousandths(c.ratio_difference)) + " ± " +
                                fmt("%.3f", c.ratio_difference_ci95)
                          : std::string("–"))
       << " | "
       << fmt("%+.3f", rounded_to_thousandths(c.spl_difference)) + " ± " +
              fmt("%.3f", c.spl_difference_ci95)
       << " |\n";
  }
  md << "\n";
}
}  // namespace

std::string suite_markdown(const std::vector<SuiteRow>& rows, const std::string& baseline) {
  std::ostringstream md;
  const auto modes = ordered(rows, &SuiteRow::knowledge);
  const auto planners = ordered(rows, &SuiteRow::planner);
  const auto charts = ordered(rows, &SuiteRow::chart);
  for (const auto& mode : modes) {
    md << "### knowledge: " << mode << "\n\n";
    md << "| planner | episodes | success | collisions | out of bounds | timeouts | "
          "mean path / optimum | SPL | decision µs mean / p99 | after the move µs p99 |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : planners) {
      int n = 0, goals = 0, coll = 0, oob = 0, to = 0, ratio_n = 0, spl_n = 0;
      double ratio_sum = 0.0, spl_sum = 0.0, dec_sum = 0.0, dec_p99 = 0.0, after_p99 = 0.0;
      int cells = 0;
      for (const auto& r : rows) {
        if (r.knowledge != mode || r.planner != p) continue;
        const auto& s = r.summary;
        n += s.episodes;
        goals += s.goals;
        coll += s.collisions;
        oob += s.out_of_bounds;
        to += s.timeouts;
        // Each mean weighed by the episodes it is over, so the pooled mean is the mean over
        // all of them (a pair without an optimum counts in neither).
        ratio_sum += s.mean_path_length_ratio * s.ratio_episodes;
        ratio_n += s.ratio_episodes;
        spl_sum += s.spl * s.spl_episodes;
        spl_n += s.spl_episodes;
        dec_sum += r.decision_us_mean;
        dec_p99 = std::max(dec_p99, r.decision_us_p99);
        after_p99 = std::max(after_p99, r.after_action_us_p99);
        ++cells;
      }
      if (cells == 0) continue;
      md << "| " << p << " | " << n << " | " << fmt("%.1f %%", n ? 100.0 * goals / n : 0.0) << " | "
         << coll << " | " << oob << " | " << to << " | "
         << (ratio_n ? fmt("%.3f", ratio_sum / ratio_n) : std::string("–")) << " | "
         << (spl_n ? fmt("%.3f", spl_sum / spl_n) : std::string("–")) << " | "
         << fmt("%.1f", dec_sum / cells) << " / " << fmt("%.1f", dec_p99) << " | "
         << fmt("%.1f", after_p99) << " |\n";
    }
    md << "\nSuccess per chart:\n\n| planner |";
    for (const auto& c : charts) md << " " << c << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < charts.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& p : planners) {
      md << "| " << p << " |";
      for (const auto& c : charts) {
        const SuiteRow* row = find_row(rows, c, mode, p);
        md << " " << (row ? fmt("%.0f %%", 100.0 * row->summary.success_rate) : std::string("–")) << " |";
      }
      md << "\n";
    }
    md << "\n";
    if (!baseline.empty()) paired_table(md, rows, mode, planners, charts, baseline);
  }
  return md.str();
}

}  // namespace usv::eval
