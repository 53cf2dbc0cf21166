#include "usv/graph/logger_app.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "usv/dds/conversions.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/security.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/graph/still_waiting.hpp"
#include "usv/graph/world_from_scenario.hpp"
#include "usv/pictures/chart_render.hpp"
#include "usv/route_export/path_export.hpp"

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
  for (const auto& c : cells)
    s += (s.empty() ? "" : ";") + std::to_string(c.x) + ":" + std::to_string(c.y);
  return s;
}

std::string csv_row(const eval::EpisodeRecord& r, bool fleet) {
  std::ostringstream row;
  if (fleet) row << r.vessel << ",";
  row << r.index << "," << r.start.x << "," << r.start.y << "," << r.goal.x << "," << r.goal.y
      << "," << core::outcome_name(r.outcome) << "," << r.steps << "," << r.path_length_m << ","
      << r.optimal_length_m << "," << r.episode_return << "," << csv_path(r.path) << "\n";
  return row.str();
}

std::shared_ptr<const core::Grid> truth_of(const LoggerAppConfig& config) {
  if (!config.scenario || config.scenario->knowledge.mode == knowledge::KnowledgeMode::kKnown)
    return nullptr;
  return world_from_scenario(*config.scenario).world.truth;
}

// After the last episode the logger waits, at most `grace`, for a chart still missing and
// until /rosout has been quiet for `rosout_quiet`: a node of a short run may be matched only
// now, and its transient-local log lines then arrive (seen under load: a planner's lines
// missing from a run that ended 0.5 s after the logger started). A secured node must first
// finish a PKI-DH handshake with the logger, and on a loaded machine one took longer than a
// whole 1.5 s fleet run: with 300 ms, Fleet.TwoSecuredVessels... lost a planner's lines in 3
// of 16 runs (two at a time). So both are longer when the node is secured.
struct EndWaits {
  std::chrono::milliseconds grace;
  std::chrono::milliseconds rosout_quiet;
};
EndWaits end_waits() {
  bool secured = false;
  try {
    secured = dds::SecuritySettings::from_environment().enabled;
  } catch (const std::exception&) {  // the node refused a bad environment before this
  }
  return secured ? EndWaits{5000ms, 2500ms} : EndWaits{2000ms, 300ms};
}

// "usv1:3" for episode 3 of /usv1 in a fleet's paths.png; "3" for one vessel.
std::string path_label(const eval::EpisodeRecord& e) {
  return (e.vessel.empty() ? "" : e.vessel.substr(e.vessel.rfind('/') + 1) + ":") +
         std::to_string(e.index);
}
}  // namespace

std::vector<std::string> parse_vessel_list(const std::string& what, const std::string& list) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const auto end = std::min(list.find(',', begin), list.size());
    const std::string ns = list.substr(begin, end - begin);
    if (const auto why = names::namespace_problem(ns); !why.empty()) {
      throw std::invalid_argument(what + " " + list + ": \"" + ns +
                                  "\" is not a valid ROS 2 namespace: it " + why);
    }
    if (std::find(out.begin(), out.end(), ns) != out.end())
      throw std::invalid_argument(what + " " + list + ": " + ns + " is named twice");
    out.push_back(ns);
    begin = end + 1;
  }
  return out;
}

LoggerApp::LoggerApp(const LoggerAppConfig& config)
    : config_(config),
      rules_(config.scenario ? config.scenario->episode.motion : core::MotionRules{}),
      mode_(config.scenario ? config.scenario->knowledge.mode : knowledge::KnowledgeMode::kKnown),
      truth_(truth_of(config)),
      out_(open_outputs(config.out_dir, config.resume, !config.vessels.empty(), kept_)),
      node_(config.names.logger_name("logger"), config.domain_id),
      rosout_reader_(node_.make_reader<rcl_interfaces::msg::LogPubSubType>(
          dds::topics::kRosout, dds::profiles::kRosoutReader)),
      chart_reader_(node_.make_reader<nav_msgs::msg::OccupancyGridPubSubType>(
          config.names.dds_topic(dds::relative_topics::kChart), dds::profiles::kLatchedReader)),
      log_(node_),
      grid_(truth_) {
  const EndWaits waits = end_waits();
  end_grace_ = waits.grace;
  rosout_quiet_ = waits.rosout_quiet;
  report_.planner = "dds";
  report_.knowledge = knowledge::to_string(mode_);
  auto add_vessel = [&](const std::string& label, const names::NameResolver& names) {
    Vessel v;
    v.label = label;
    v.topic = names.resolve(dds::relative_topics::kEpisode);
    v.reader = node_.make_reader<usv_msgs::msg::EpisodeEventPubSubType>(
        names.dds_topic(dds::relative_topics::kEpisode), dds::profiles::kEventsReader);
    vessels_.push_back(std::move(v));
  };
  if (fleet()) {
    for (const auto& ns : config_.vessels) add_vessel(ns, names::NameResolver(ns));
  } else {
    add_vessel("", config_.names);
  }
  for (auto& e : kept_) {
    for (auto& v : vessels_) {
      if (v.label == e.vessel) v.written.insert(static_cast<std::uint32_t>(e.index));
    }
  }
  report_.episodes = std::move(kept_);
  if (grid_) name_chart();
}

LoggerApp::Outputs LoggerApp::open_outputs(const std::string& out_dir, bool resume, bool fleet,
                                           std::vector<eval::EpisodeRecord>& kept) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    throw std::runtime_error("--out " + out_dir + ": cannot create the output folder (" +
                             ec.message() + ")");
  }
  Outputs out;
  out.dir = out_dir;
  const auto json_path = out.dir / "episodes.json";
  if (resume) {
    // The error_code overload: a path the file system refuses (past PATH_MAX with the file's
    // name, a folder without search permission) would otherwise escape as filesystem_error.
    resume = std::filesystem::exists(json_path, ec);
    if (ec) {
      throw std::runtime_error("--out " + out_dir + ": cannot look up episodes.json to resume (" +
                               ec.message() + ")");
    }
  }
  if (resume) {
    std::ifstream in(json_path);
    try {
      const auto earlier = nlohmann::json::parse(in);
      for (const auto& e : earlier.at("episodes")) kept.push_back(eval::episode_from_json(e));
    } catch (const std::exception& e) {
      throw std::runtime_error(json_path.string() + ": cannot resume from it: " + e.what());
    }
  }
  // The CSV row of an episode is written before episodes.json; rebuilt from the JSON, a
  // row the earlier logger wrote (even half) just before it died is not there twice.
  std::string csv =
      std::string(fleet ? "vessel," : "") +
      "episode,start_x,start_y,goal_x,goal_y,outcome,steps,path_length_m,optimal_length_m,"
      "return,path\n";
  for (const auto& r : kept) csv += csv_row(r, fleet);
  eval::write_text_file(out.dir / "episodes.csv", csv);
  out.log_file.open(out.dir / "log.txt", resume ? std::ios::app : std::ios::trunc);
  out.csv.open(out.dir / "episodes.csv", std::ios::app);
  if (!out.log_file || !out.csv)
    throw std::runtime_error(out_dir + ": cannot write log.txt / episodes.csv");
  return out;
}

int LoggerApp::run() {
  log_.info("logging to " + config_.out_dir);
  StillWaiting still_waiting;
  while (!node_.stopping()) {
    node_.wait(pending_.empty() && !last_seen_ ? 500ms : 50ms);
    drain();
    if (run_is_over(std::chrono::steady_clock::now())) break;
    if (const auto waited = still_waiting.due()) report_silent_vessels(*waited);
  }
  final_pass_ = true;
  drain();
  finish();
  for (const auto& v : vessels_) {
    if (v.lost) return 1;
  }
  return 0;
}

void LoggerApp::report_silent_vessels(long long waited_s) {
  // Only before a vessel's first event: a long episode later on is no stall.
  std::string silent;
  for (const auto& v : vessels_) {
    if (v.heard) continue;
    silent += (silent.empty() ? "" : ", ") + v.topic + " " + std::to_string(v.reader.matched()) +
              " simulators matched";
  }
  if (silent.empty()) return;
  log_.warn("still waiting for episode events after " + std::to_string(waited_s) + " s: " + silent +
            "; " + node_.peer_report());
}

void LoggerApp::drain() {
  take_charts();
  take_log_lines();
  take_events();
  record_pending();
}

void LoggerApp::take_charts() {
  nav_msgs::msg::OccupancyGrid chart_msg;
  while (chart_reader_.take(chart_msg)) {
    auto received = std::make_shared<const core::Grid>(dds::from_occupancy_grid(chart_msg));
    if (!truth_) {
      grid_ = received;
      name_chart();
    } else if (received->width() != truth_->width() || received->height() != truth_->height()) {
      log_.warn("the chart on " + config_.names.resolve(dds::relative_topics::kChart) + " (" +
                std::to_string(received->width()) + "x" + std::to_string(received->height()) +
                ") is not a belief of the scenario's chart (" + std::to_string(truth_->width()) +
                "x" + std::to_string(truth_->height()) + ")");
    }
  }
}

void LoggerApp::take_log_lines() {
  rcl_interfaces::msg::Log line;
  while (rosout_reader_.take(line)) {
    last_rosout_at_ = std::chrono::steady_clock::now();
    out_.log_file << format_stamp(line.stamp()) << " ["
                  << dds::level_name(static_cast<dds::LogLevel>(line.level())) << "] ["
                  << line.name() << "]: " << line.msg() << "\n";
    out_.log_file.flush();
  }
}

void LoggerApp::take_events() {
  bool all_over = true;
  for (auto& v : vessels_) {
    // Read before taking: what a simulator wrote before it left is taken below.
    const bool left = v.reader.matched_total() > 0 && v.reader.matched() == 0;
    take_events(v);
    if (fleet() && left && !v.last_seen && !v.lost) {
      v.lost = true;
      log_.error("the simulator of " + v.label +
                 " left before its last episode: its remaining episodes are not logged");
    }
    all_over = all_over && (v.last_seen || v.lost);
  }
  last_seen_ = all_over;
}

void LoggerApp::take_events(Vessel& v) {
  usv_msgs::msg::EpisodeEvent ev;
  while (v.reader.take(ev)) {
    v.heard = true;
    v.last_seen = v.last_seen || ev.last_episode();
    // Resumed, or the simulator's history brings an episode again: written once only.
    if (v.written.count(ev.episode())) {
      ++skipped_events_;
      continue;
    }
    if (ev.step() == 0) v.begun.insert(ev.episode());
    if (!v.begun.count(ev.episode())) {
      if (v.joined_mid_episode.insert(ev.episode()).second) {
        log_.info("joined during episode " + std::to_string(ev.episode()) +
                  (v.label.empty() ? "" : " of " + v.label) + " (at step " +
                  std::to_string(ev.step()) + "): it is not logged");
      }
      continue;
    }
    if (auto done = v.assembler.add(ev)) {
      done->vessel = v.label;
      pending_.push_back(*done);
    }
  }
}

void LoggerApp::record_pending() {
  if (!grid_ && !final_pass_) return;
  if (pending_.empty()) return;
  // One rewrite of the files for all that came together: a logger behind the simulator
  // catches up instead of redrawing the chart for every episode.
  for (auto& done : pending_) record(done);
  pending_.clear();
  write_outputs(false);
}

void LoggerApp::record(eval::EpisodeRecord done) {
  if (grid_) done.optimal_length_m = eval::optimal_length_m(*grid_, rules_, done.start, done.goal);
  report_.episodes.push_back(done);
  const auto& r = report_.episodes.back();
  for (auto& v : vessels_) {
    if (v.label == r.vessel) v.written.insert(static_cast<std::uint32_t>(r.index));
  }
  out_.csv << csv_row(r, fleet());
  out_.csv.flush();
  if (!header_printed_) {
    std::cout << (fleet() ? "vessel  " : "") << eval::format_table_header() << "\n";
    header_printed_ = true;
  }
  if (fleet()) std::cout << r.vessel << "  ";
  std::cout << eval::format_table_row(r) << std::endl;
  if (!r.plan_status.ok())
    std::cout << "      plan " << planning::to_string(r.plan_status) << std::endl;
}

void LoggerApp::write_outputs(bool final) {
  eval::write_json_file(out_.dir / "episodes.json", eval::to_json(report_));
  if (!grid_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!final && now - png_written_at_ < 1s) return;
  png_written_at_ = now;
  std::vector<pictures::DrawnPath> paths;
  for (const auto& e : report_.episodes) {
    paths.push_back({e.path, e.outcome == core::Outcome::kGoal, e.goal, path_label(e),
                     core::outcome_name(e.outcome)});
  }
  pictures::RenderOptions options;
  options.title = report_.chart + ": " + std::to_string(report_.episodes.size()) + " episodes" +
                  (truth_ ? " (" + report_.knowledge + ", true chart)" : std::string());
  look_up_geo();
  if (geo_reference_) options.geo = geo_reference_->bounds();
  pictures::render_chart_png(*grid_, paths, out_.dir / "paths.png", options);
  if (geo_reference_) {  // the paths for chartplotters and GIS tools, as usv eval --geojson/--gpx
    route_export::write_geojson(report_, *geo_reference_, out_.dir / "paths.geojson");
    route_export::write_gpx(report_, *geo_reference_, out_.dir / "paths.gpx");
  }
}

void LoggerApp::look_up_geo() {
  if (geo_looked_up_ || !config_.scenario) return;
  geo_looked_up_ = true;
  // The chart on /usv/chart carries no geo reference (nav_msgs/OccupancyGrid has none); the
  // scenario's chart YAML does, and it is the one drawn when the sizes agree.
  try {
    const auto bounds = chart_io::load_geo_bounds(config_.scenario->chart_path, grid_->width(), grid_->height());
    if (bounds) geo_reference_ = std::make_unique<geo::GeoReference>(*bounds, grid_->resolution(), report_.chart);
  } catch (const std::exception& e) {
    log_.warn(std::string("no lat/lon for paths.png, paths.geojson and paths.gpx: ") + e.what());
  }
}

void LoggerApp::name_chart() {
  // As usv eval names it (the chart YAML's stem) when the scenario says which chart it is;
  // the chart on /usv/chart carries no name.
  report_.chart = config_.scenario ? config_.scenario->chart_path.stem().string()
                                   : "chart " + std::to_string(grid_->width()) + "x" + std::to_string(grid_->height());
}

bool LoggerApp::run_is_over(std::chrono::steady_clock::time_point now) {
  if (last_seen_ && !last_seen_at_) last_seen_at_ = now;
  if (!last_seen_ || !config_.exit_after_last_episode) return false;
  const bool waited_enough = now - *last_seen_at_ > end_grace_;
  const bool rosout_quiet = now - std::max(last_rosout_at_, *last_seen_at_) > rosout_quiet_;
  return waited_enough || (pending_.empty() && rosout_quiet);
}

void LoggerApp::finish() {
  if (!grid_ && !report_.episodes.empty()) {
    std::cerr << "[WARN] [logger]: no chart on /usv/chart: optimal_length_m is 0 in episodes.csv\n";
  }
  write_outputs(true);
  if (!report_.episodes.empty())
    std::cout << eval::format_summary(eval::summarise(report_.episodes)) << std::endl;
  long long incomplete = 0, gaps = 0;
  for (const auto& v : vessels_) {
    incomplete += v.assembler.incomplete();
    gaps += v.assembler.gaps();
  }
  if (incomplete > 0) {
    std::cerr << "[ERROR] [logger]: " << incomplete
              << " episodes began before the first event received and are not in the files\n";
  }
  if (gaps > 0) {
    std::cerr << "[WARN] [logger]: " << gaps << " gaps in the lockstep step numbers\n";
  }
}

}  // namespace usv::graph
