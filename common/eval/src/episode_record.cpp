#include "usv/eval/episode_record.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace usv::eval {

double success_length_weight(const EpisodeRecord& e) {
  if (e.outcome != core::Outcome::kGoal) return 0.0;
  return e.optimal_length_m / std::max(e.path_length_m, e.optimal_length_m);
}

Summary summarise(const std::vector<EpisodeRecord>& episodes) {
  Summary s;
  s.episodes = static_cast<int>(episodes.size());
  double ratio_sum = 0.0, spl_sum = 0.0;
  int ratio_n = 0, spl_n = 0;
  double ret = 0.0;
  double steps = 0.0;
  for (const auto& e : episodes) {
    switch (e.outcome) {
      case core::Outcome::kGoal: ++s.goals; break;
      case core::Outcome::kCollision: ++s.collisions; break;
      case core::Outcome::kOutOfBounds: ++s.out_of_bounds; break;
      case core::Outcome::kTimeout: ++s.timeouts; break;
      case core::Outcome::kRunning: break;
    }
    if (e.outcome == core::Outcome::kGoal && e.optimal_length_m > 0) {
      ratio_sum += e.path_length_m / e.optimal_length_m;
      ++ratio_n;
    }
    if (e.optimal_length_m > 0) {
      spl_sum += success_length_weight(e);
      ++spl_n;
    }
    ret += e.episode_return;
    steps += e.steps;
  }
  if (s.episodes > 0) {
    s.success_rate = static_cast<double>(s.goals) / s.episodes;
    s.mean_return = ret / s.episodes;
    s.mean_steps = steps / s.episodes;
  }
  s.mean_path_length_ratio = ratio_n > 0 ? ratio_sum / ratio_n : 0.0;
  s.spl = spl_n > 0 ? spl_sum / spl_n : 0.0;
  s.ratio_episodes = ratio_n;
  s.spl_episodes = spl_n;
  return s;
}

core::Outcome outcome_from_name(const std::string& name) {
  for (auto o : {core::Outcome::kRunning, core::Outcome::kGoal, core::Outcome::kCollision,
                 core::Outcome::kOutOfBounds, core::Outcome::kTimeout}) {
    if (name == core::outcome_name(o)) return o;
  }
  throw std::invalid_argument("unknown outcome \"" + name + "\"");
}

namespace {
nlohmann::json cell_json(core::Cell c) { return nlohmann::json::array({c.x, c.y}); }
core::Cell cell_from(const nlohmann::json& j) { return {j.at(0).get<int>(), j.at(1).get<int>()}; }
}  // namespace

nlohmann::json to_json(const EpisodeRecord& r) {
  nlohmann::json path = nlohmann::json::array();
  for (const auto& c : r.path) path.push_back(cell_json(c));
  nlohmann::json j = {{"index", r.index},
                      {"start", cell_json(r.start)},
                      {"goal", cell_json(r.goal)},
                      {"outcome", core::outcome_name(r.outcome)},
                      {"steps", r.steps},
                      {"path_length_m", r.path_length_m},
                      {"optimal_length_m", r.optimal_length_m},
                      {"return", r.episode_return},
                      {"path", path}};
  // Only failures: a run whose plans all succeeded keeps the layout it always had.
  if (!r.plan_status.ok()) {
    j["plan_status"] = {{"code", planning::status_name(r.plan_status.code)},
                        {"message", r.plan_status.message}};
  }
  if (!r.vessel.empty()) j["vessel"] = r.vessel;
  return j;
}

EpisodeRecord episode_from_json(const nlohmann::json& j) {
  EpisodeRecord r;
  r.index = j.at("index").get<int>();
  r.start = cell_from(j.at("start"));
  r.goal = cell_from(j.at("goal"));
  r.outcome = outcome_from_name(j.at("outcome").get<std::string>());
  r.steps = j.at("steps").get<int>();
  r.path_length_m = j.at("path_length_m").get<double>();
  r.optimal_length_m = j.at("optimal_length_m").get<double>();
  r.episode_return = j.at("return").get<double>();
  for (const auto& c : j.at("path")) r.path.push_back(cell_from(c));
  if (j.contains("plan_status")) {
    const auto& s = j.at("plan_status");
    r.plan_status = {planning::plan_code_from_name(s.at("code").get<std::string>()),
                     s.at("message").get<std::string>()};
  }
  if (j.contains("vessel")) r.vessel = j.at("vessel").get<std::string>();
  return r;
}

nlohmann::json to_json(const EvalReport& report) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const auto& e : report.episodes) episodes.push_back(to_json(e));
  const Summary s = summarise(report.episodes);
  return {{"chart", report.chart},
          {"planner", report.planner},
          {"seed", report.seed},
          {"knowledge", report.knowledge},
          {"decision_us", {{"mean", report.decision_us_mean}, {"p99", report.decision_us_p99}}},
          {"after_action_us", {{"p99", report.after_action_us_p99}}},
          {"episodes", episodes},
          {"summary",
           {{"episodes", s.episodes},
            {"success_rate", s.success_rate},
            {"mean_path_length_ratio", s.mean_path_length_ratio},
            {"spl", s.spl},
            {"goals", s.goals},
            {"collisions", s.collisions},
            {"out_of_bounds", s.out_of_bounds},
            {"timeouts", s.timeouts},
            {"mean_return", s.mean_return},
            {"mean_steps", s.mean_steps}}}};
}

void write_json_file(const std::filesystem::path& path, const nlohmann::json& j) {
  write_text_file(path, j.dump(2) + "\n");
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path.string() + " (is the folder writable?)");
    out << text;
    if (!out) throw std::runtime_error("error writing " + path.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // no half-named file left beside it
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

std::string format_table_header() {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%4s  %-11s %-11s %-13s %6s %11s %11s %6s %9s", "ep", "start",
                "goal", "outcome", "steps", "length_m", "optimal_m", "ratio", "return");
  return buf;
}

std::string format_table_row(const EpisodeRecord& r) {
  char buf[200];
  const double ratio = r.optimal_length_m > 0 ? r.path_length_m / r.optimal_length_m : 0.0;
  std::snprintf(buf, sizeof buf, "%4d  %-11s %-11s %-13s %6d %11.1f %11.1f %6.3f %9.2f", r.index,
                core::to_string(r.start).c_str(), core::to_string(r.goal).c_str(),
                core::outcome_name(r.outcome), r.steps, r.path_length_m, r.optimal_length_m, ratio,
                r.episode_return);
  return buf;
}

std::string format_summary(const Summary& s) {
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "episodes %d  success %.1f%%  mean length ratio %.3f  collisions %d  "
                "out_of_bounds %d  timeouts %d  mean return %.2f  SPL %.3f",
                s.episodes, 100.0 * s.success_rate, s.mean_path_length_ratio, s.collisions,
                s.out_of_bounds, s.timeouts, s.mean_return, s.spl);
  return buf;
}

}  // namespace usv::eval
