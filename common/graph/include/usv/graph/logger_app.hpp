#pragma once
// The logger node: the /rosout aggregator and the episode recorder. Writes, in its
// output folder:
//   log.txt        every /rosout line of every node, timestamped
//   episodes.csv   one row per finished episode (as it finishes)
//   episodes.json  the same episodes in `usv eval`'s JSON layout
//   paths.png      the chart with every episode's path
// and prints a table row per episode. Optimal lengths and paths.png are of the TRUE
// chart: the one on /usv/chart, unless the scenario's knowledge mode is partial or
// unknown, when /usv/chart is only the planners' belief and the logger builds the truth
// from the scenario (world_from_scenario.hpp), as the simulator does.
//
// Resuming (`resume`: a logger respawned by `usv launch`, or --resume) continues the
// files of an earlier logger in the same folder: the episodes of its episodes.json
// (written atomically, so whole) are kept, episodes.csv is rewritten from them and then
// appended to, log.txt is appended to. Episodes it already holds are skipped when the
// simulator's events (transient local) bring them again; an episode whose first events
// are no longer in the simulator's history is reported, not written half.
//
// A fleet (`vessels`: the namespaces /usv1, /usv2, ... of several simulators on one domain)
// is logged by one logger: it reads each vessel's episode topic (/usv1/episode, ...), keeps
// episodes apart by (vessel, episode index), since every simulator counts its episodes from
// 0, and writes the vessel of each: a first `vessel` column in episodes.csv, "vessel" in
// episodes.json, "usv1:3" in paths.png. The run is over when every vessel's last episode has
// ended. The chart is the logger's own (its namespace's chart topic): a fleet shares one.
// A vessel whose simulator leaves before its last episode (it failed: the launcher lets the
// others go on) is reported and counts as over, and the logger then exits with status 1.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "rcl_interfaces/msg/LogPubSubTypes.h"
#include "usv/core/grid.hpp"
#include "usv/dds/node.hpp"
#include "usv/dds/rosout.hpp"
#include "usv/eval/evaluation.hpp"
#include "usv/geo/geo_reference.hpp"
#include "usv/graph/episode_assembler.hpp"
#include "usv/knowledge/knowledge.hpp"
#include "usv/names/names.hpp"
#include "usv/scenario/scenario.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"

namespace usv::graph {

struct LoggerAppConfig {
  std::string out_dir = "runs/latest";
  int domain_id = 0;
  bool exit_after_last_episode = false;  // stop once the simulator reports its last one
  // The simulator's scenario (--scenario): its rules for the optimal lengths, its
  // knowledge block for the truth. None: default rules, the chart on /usv/chart.
  std::optional<scenario::Scenario> scenario;
  bool resume = false;        // continue the files already in out_dir (see above)
  names::NameResolver names;  // its namespace (the chart, and the one vessel by default)
  // The namespaces of the vessels whose episodes it logs; empty: the one vessel of its own
  // namespace, and the files have no vessel column (as before fleets).
  std::vector<std::string> vessels;
};

// "/usv1,/usv2" -> {"/usv1", "/usv2"}; throws std::invalid_argument naming `what` and the
// value when one is not a valid ROS 2 namespace or comes twice.
std::vector<std::string> parse_vessel_list(const std::string& what, const std::string& list);

class LoggerApp {
 public:
  // Creates the folder, log.txt and episodes.csv, builds the truth (knowledge mode partial,
  // unknown), then the node and its readers (/rosout, /usv/episode, /usv/chart); or throws.
  explicit LoggerApp(const LoggerAppConfig& config);
  int run();
  void stop() { node_.stop(); }

 private:
  // The files written as the run goes; episodes.json and paths.png are rewritten whole.
  struct Outputs {
    std::filesystem::path dir;
    std::ofstream log_file;  // log.txt
    std::ofstream csv;       // episodes.csv
  };
  // Resuming, the episodes of an earlier logger's episodes.json come back in `kept`.
  // With `fleet`, episodes.csv has a first column `vessel`.
  static Outputs open_outputs(const std::string& out_dir, bool resume, bool fleet,
                              std::vector<eval::EpisodeRecord>& kept);

  // Takes everything received, even after a stop request, so nothing is lost.
  void drain();
  void take_charts();
  void take_log_lines();
  void take_events();
  // One vessel's episode events, and what the logger knows of its episodes.
  struct Vessel {
    std::string label;  // its namespace; "" with one vessel (no vessel column)
    std::string topic;  // its /usv/episode, resolved
    dds::Reader<usv_msgs::msg::EpisodeEventPubSubType> reader;
    EpisodeAssembler assembler;
    // Episodes whose step 0 arrived: a logger that joins mid-episode cannot rebuild that
    // episode's path or step count, so it logs only those that it saw begin.
    std::set<std::uint32_t> begun;
    std::set<std::uint32_t> joined_mid_episode;
    std::set<std::uint32_t> written;  // episode indices in the files
    bool heard = false;               // an event of it has come
    bool last_seen = false;           // the simulator's last episode has ended
    bool lost = false;                // its simulator left before that (a fleet: an error)
  };
  void take_events(Vessel& vessel);
  // Every StillWaiting::kEvery until each vessel has sent an event: which are silent, how many
  // simulators each has matched, and the peers (secured: which are not authenticated).
  void report_silent_vessels(long long waited_s);
  bool fleet() const { return !config_.vessels.empty(); }
  // An episode's optimal length needs the chart, which can reach a logger that started
  // late after the first episodes: they wait in pending_ until it is here (or the end).
  void record_pending();
  void record(eval::EpisodeRecord done);
  // episodes.json; paths.png at most once a second (its drawing grows with the run) unless
  // `final`.
  void write_outputs(bool final);
  void look_up_geo();
  void name_chart();
  bool run_is_over(std::chrono::steady_clock::time_point now);
  void finish();

  LoggerAppConfig config_;
  core::MotionRules rules_;
  knowledge::KnowledgeMode mode_ = knowledge::KnowledgeMode::kKnown;
  std::shared_ptr<const core::Grid> truth_;  // null: the chart on /usv/chart is the truth
  std::vector<eval::EpisodeRecord> kept_;    // from an earlier logger (resume), before out_
  Outputs out_;
  dds::DdsNode node_;
  dds::Reader<rcl_interfaces::msg::LogPubSubType> rosout_reader_;
  dds::Reader<nav_msgs::msg::OccupancyGridPubSubType> chart_reader_;
  dds::RosoutLogger log_;

  // What has arrived so far.
  std::shared_ptr<const core::Grid> grid_;  // the truth, or (known mode) the chart once here
  // Where grid_ is on Earth, for paths.png's degree ticks and the paths in lat/lon
  // (paths.geojson, paths.gpx): the scenario's chart YAML's geo block, looked up once grid_
  // is here (none without a scenario or a geo block).
  std::unique_ptr<geo::GeoReference> geo_reference_;
  bool geo_looked_up_ = false;
  std::vector<Vessel> vessels_;
  eval::EvalReport report_;
  long long skipped_events_ = 0;              // of episodes already written
  std::vector<eval::EpisodeRecord> pending_;  // ended before the chart arrived
  bool last_seen_ = false;                    // every vessel's last episode has ended
  std::optional<std::chrono::steady_clock::time_point> last_seen_at_;
  std::chrono::steady_clock::time_point last_rosout_at_{};
  // After the last episode: the longest wait, and the /rosout quiet that ends it sooner
  // (longer for a secured node; logger_app.cpp says why).
  std::chrono::milliseconds end_grace_{};
  std::chrono::milliseconds rosout_quiet_{};
  bool header_printed_ = false;
  std::chrono::steady_clock::time_point png_written_at_{};
  bool final_pass_ = false;
};

}  // namespace usv::graph
