#include "usv/graph/logger_app.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "rcl_interfaces/msg/LogPubSubTypes.h"
#include "usv/chart_io/chart_render.hpp"
#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/graph/episode_assembler.hpp"
#include "usv/graph/world_from_scenario.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"

namespace usv::graph {

using namespace std::chrono_literals;

namespace {
std::string format_stamp(const builtin_interfaces::msg::Time& t) {
  std::time_t secs = t.sec();
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[96];
  std::snprintf(out, sizeof out, "%s.%03uZ", buf, t.nanosec() / 1000000u);
  return out;
}

std::string csv_path(const std::vector<core::Cell>& cells) {
  std::string s;
  for (const auto& c : cells) s += (s.empty() ? "" : ";") + std::to_string(c.x) + ":" + std::to_string(c.y);
  return s;
}
}  // namespace

LoggerApp::LoggerApp(const LoggerAppConfig& config) : config_(config), node_("logger", config.domain_id) {
  std::error_code ec;
  std::filesystem::create_directories(config_.out_dir, ec);
  if (ec || !std::filesystem::is_directory(config_.out_dir)) {
    throw std::runtime_error("--out " + config_.out_dir + ": cannot create the output folder (" + ec.message() + ")");
  }
  if (config_.scenario) {
    rules_ = config_.scenario->episode.motion;
    mode_ = config_.scenario->knowledge.mode;
    if (mode_ != knowledge::KnowledgeMode::kKnown)
      truth_ = world_from_scenario(*config_.scenario).world.truth;
  }
}

int LoggerApp::run() {
  const std::filesystem::path out(config_.out_dir);
  std::ofstream log_file(out / "log.txt", std::ios::trunc);
  std::ofstream csv(out / "episodes.csv", std::ios::trunc);
  if (!log_file || !csv) throw std::runtime_error(config_.out_dir + ": cannot write log.txt / episodes.csv");
  csv << "episode,start_x,start_y,goal_x,goal_y,outcome,steps,path_length_m,optimal_length_m,return,path\n";
  csv.flush();

  auto rosout_reader = node_.make_reader<rcl_interfaces::msg::LogPubSubType>(dds::topics::kRosout,
                                                                           dds::profiles::kRosoutReader);
  auto event_reader = node_.make_reader<usv_msgs::msg::EpisodeEventPubSubType>(
      dds::topics::kEpisode, dds::profiles::kEventsReader);
  auto chart_reader = node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
      dds::topics::kChart, dds::profiles::kLatchedReader);
  dds::RosoutLogger log(node_);
  log.info("logging to " + config_.out_dir);

  // The truth: built from the scenario, or (known mode) the chart when it arrives.
  std::shared_ptr<const core::Grid> grid = truth_;
  const core::MotionRules rules = rules_;
  EpisodeAssembler assembler;
  eval::EvalReport report;
  report.planner = "dds";
  report.knowledge = knowledge::to_string(mode_);
  auto name_chart = [&] {
    report.chart = "chart " + std::to_string(grid->width()) + "x" + std::to_string(grid->height());
  };
  if (grid) name_chart();
  bool last_seen = false;
  bool header_printed = false;
  rcl_interfaces::msg::Log line;
  usv_msgs::msg::EpisodeEvent ev;
  nav_msgs::msg::OccupancyGrid chart_msg;

  auto write_outputs = [&] {
    eval::write_json_file(out / "episodes.json", eval::to_json(report));
    if (grid) {
      std::vector<chart_io::DrawnPath> paths;
      for (const auto& e : report.episodes) {
        paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal, std::to_string(e.index)});
      }
      chart_io::render_chart_png(
          *grid, paths, out / "paths.png",
          {6, report.chart + ": " + std::to_string(report.episodes.size()) + " episodes" +
                  (truth_ ? " (" + report.knowledge + ", true chart)" : std::string())});
    }
  };

  std::vector<eval::EpisodeRecord> pending;  // ended before the chart arrived
  std::chrono::steady_clock::time_point last_rosout_at{};
  bool final_pass = false;
  auto record = [&](eval::EpisodeRecord done) {
    if (grid) done.optimal_length_m = eval::optimal_length_m(*grid, rules, done.start, done.goal);
    report.episodes.push_back(done);
    const auto& r = report.episodes.back();
    csv << r.index << "," << r.start.x << "," << r.start.y << "," << r.goal.x << "," << r.goal.y << ","
        << core::outcome_name(r.outcome) << "," << r.steps << "," << r.path_length_m << ","
        << r.optimal_length_m << "," << r.episode_return << "," << csv_path(r.path) << "\n";
    csv.flush();
    if (!header_printed) {
      std::cout << eval::format_table_header() << "\n";
      header_printed = true;
    }
    std::cout << eval::format_table_row(r) << std::endl;
    if (!r.plan_status.ok()) std::cout << "      plan " << planning::to_string(r.plan_status) << std::endl;
    write_outputs();
  };

  // Drain everything received, even after a stop request, so nothing is lost.
  auto drain = [&] {
    while (chart_reader.take(chart_msg)) {
      auto received = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
      if (!truth_) {
        grid = received;
        name_chart();
      } else if (received->width() != truth_->width() || received->height() != truth_->height()) {
        log.warn("the chart on /usv/chart (" + std::to_string(received->width()) + "x" +
                 std::to_string(received->height()) +
                 ") is not a belief of the scenario's chart (" + std::to_string(truth_->width()) +
                 "x" + std::to_string(truth_->height()) + ")");
      }
    }
    while (rosout_reader.take(line)) {
      last_rosout_at = std::chrono::steady_clock::now();
      log_file << format_stamp(line.stamp()) << " [" << dds::level_name(static_cast<dds::LogLevel>(line.level()))
               << "] [" << line.name() << "]: " << line.msg() << "\n";
      log_file.flush();
    }
    while (event_reader.take(ev)) {
      last_seen = last_seen || ev.last_episode();
      if (auto done = assembler.add(ev)) pending.push_back(*done);
    }
    // An episode's optimal length needs the chart, which can reach a logger that started
    // late after the first episodes: hold them until it is here (or until the end).
    if (grid || final_pass) {
      for (auto& done : pending) record(done);
      pending.clear();
    }
  };

  // After the last episode, wait this long at most for a chart still missing.
  constexpr auto kChartGrace = std::chrono::seconds(2);
  // ... and until /rosout has been quiet this long: a node of a short run may be discovered
  // only now, and its transient-local log lines then arrive (seen under load: a planner's
  // lines missing from a run that ended 0.5 s after the logger started).
  constexpr auto kRosoutQuiet = 300ms;
  std::optional<std::chrono::steady_clock::time_point> last_seen_at;
  while (!node_.stopping()) {
    node_.wait({&rosout_reader.data_condition(), &event_reader.data_condition(),
                &chart_reader.data_condition()},
               pending.empty() && !last_seen ? 500ms : 50ms);
    drain();
    const auto now = std::chrono::steady_clock::now();
    if (last_seen && !last_seen_at) last_seen_at = now;
    if (last_seen && config_.exit_after_last_episode) {
      const bool waited_enough = now - *last_seen_at > kChartGrace;
      const bool rosout_quiet = now - std::max(last_rosout_at, *last_seen_at) > kRosoutQuiet;
      if (waited_enough || (pending.empty() && rosout_quiet)) break;
    }
  }
  final_pass = true;
  drain();
  if (!grid && !report.episodes.empty()) {
    std::cerr << "[WARN] [logger]: no chart on /usv/chart: optimal_length_m is 0 in episodes.csv\n";
  }
  write_outputs();
  if (!report.episodes.empty()) std::cout << eval::format_summary(eval::summarise(report.episodes)) << std::endl;
  if (assembler.gaps() > 0) {
    std::cerr << "[WARN] [logger]: " << assembler.gaps() << " gaps in the lockstep step numbers\n";
  }
  return 0;
}

}  // namespace usv::graph
