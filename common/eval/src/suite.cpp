#include "usv/eval/suite.hpp"

#include <algorithm>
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
  node.allow_only({"episodes", "seed", "scenarios", "knowledge", "planners", "picture"});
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
  c.picture = node.optional<std::string>("picture", "");
  if (!c.picture.empty() &&
      std::none_of(c.planners.begin(), c.planners.end(),
                   [&](const SuitePlanner& p) { return p.name == c.picture; })) {
    node.fail("picture", "\"" + c.picture + "\" is not one of the suite's planners");
  }
  return c;
}

SuiteRow make_suite_row(const std::string& planner, const EvalReport& report) {
  return {report.chart, report.knowledge, planner, summarise(report.episodes),
          report.decision_us_mean, report.decision_us_p99};
}

nlohmann::json to_json(const std::vector<SuiteRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    const auto& s = r.summary;
    out.push_back({{"chart", r.chart},
                   {"knowledge", r.knowledge},
                   {"planner", r.planner},
                   {"episodes", s.episodes},
                   {"success_rate", s.success_rate},
                   {"collisions", s.collisions},
                   {"out_of_bounds", s.out_of_bounds},
                   {"timeouts", s.timeouts},
                   {"mean_path_length_ratio", s.mean_path_length_ratio},
                   {"decision_us_mean", r.decision_us_mean},
                   {"decision_us_p99", r.decision_us_p99}});
  }
  return out;
}

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
// Names in first-seen order.
std::vector<std::string> ordered(const std::vector<SuiteRow>& rows, std::string SuiteRow::*field) {
  std::vector<std::string> out;
  for (const auto& r : rows)
    if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
  return out;
}
}  // namespace

std::string suite_markdown(const std::vector<SuiteRow>& rows) {
  std::ostringstream md;
  const auto modes = ordered(rows, &SuiteRow::knowledge);
  const auto planners = ordered(rows, &SuiteRow::planner);
  const auto charts = ordered(rows, &SuiteRow::chart);
  for (const auto& mode : modes) {
    md << "### knowledge: " << mode << "\n\n";
    md << "| planner | episodes | success | collisions | out of bounds | timeouts | mean path / optimum | decision µs mean / p99 |\n";
    md << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : planners) {
      int n = 0, goals = 0, coll = 0, oob = 0, to = 0;
      double ratio_sum = 0.0, dec_sum = 0.0, dec_p99 = 0.0;
      int cells = 0;
      for (const auto& r : rows) {
        if (r.knowledge != mode || r.planner != p) continue;
        const auto& s = r.summary;
        n += s.episodes;
        goals += s.goals;
        coll += s.collisions;
        oob += s.out_of_bounds;
        to += s.timeouts;
        ratio_sum += s.mean_path_length_ratio * s.goals;  // pooled over successful episodes
        dec_sum += r.decision_us_mean;
        dec_p99 = std::max(dec_p99, r.decision_us_p99);
        ++cells;
      }
      if (cells == 0) continue;
      md << "| " << p << " | " << n << " | " << fmt("%.1f %%", n ? 100.0 * goals / n : 0.0) << " | "
         << coll << " | " << oob << " | " << to << " | "
         << (goals ? fmt("%.3f", ratio_sum / goals) : std::string("–")) << " | "
         << fmt("%.1f", dec_sum / cells) << " / " << fmt("%.1f", dec_p99) << " |\n";
    }
    md << "\nSuccess per chart:\n\n| planner |";
    for (const auto& c : charts) md << " " << c << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < charts.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& p : planners) {
      md << "| " << p << " |";
      for (const auto& c : charts) {
        const auto it = std::find_if(rows.begin(), rows.end(), [&](const SuiteRow& r) {
          return r.knowledge == mode && r.planner == p && r.chart == c;
        });
        md << " " << (it == rows.end() ? std::string("–") : fmt("%.0f %%", 100.0 * it->summary.success_rate)) << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace usv::eval
