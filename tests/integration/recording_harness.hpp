#pragma once
// Integration harness for recordings: runs a scenario's graph with `usv launch` on a domain of
// its own, records every topic with `usv bag record -a`, and decodes the recording so a test
// can assert on it (goals reached, no collision, message counts, lockstep steps without gaps).
//
// Every process is started in a process group of its own and killed (SIGKILL to the group)
// when its handle goes out of scope still running, so a failing test leaves nothing behind.
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sensor_msgs/msg/NavSatFix.h"
#include "usv/bag/mcap_types.hpp"
#include "usv/eval/episode_record.hpp"
#include "usv/process/child.hpp"
#include "usv_msgs/msg/EpisodeEvent.h"
#include "usv_msgs/msg/UsvState.h"

namespace usv::testing {

// The folder holding `usv` and the node binaries.
std::string bin_dir();

// A DDS domain no other test process holds (support/test_domain.hpp); `offset` names which
// of this process's domains.
int unique_domain(int offset);

// A test's child process (usv/process/child.hpp) with its output appended to a log file.
class ChildProcess {
 public:
  // Starts argv[0] (a path) with stdout and stderr appended to `log_file`; throws
  // process::SpawnError when it cannot be executed.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file);
  // SIGKILLs the group if still running (process::Child's destructor).

  void signal(int sig) {
    child_.signal(sig);
  }  // to the process only (it forwards to its own children)
  void kill_group() { child_.signal_group(SIGKILL); }
  // The exit status (128 + signal for a signalled process), or -1 on timeout.
  int wait(std::chrono::milliseconds timeout);
  bool running() { return child_.running(); }
  pid_t pid() const { return child_.pid(); }

 private:
  process::Child child_;
};

// Runs a command to completion; returns its exit status and appends its output to `output`.
int run_command(const std::vector<std::string>& argv, std::string* output = nullptr,
                std::chrono::milliseconds timeout = std::chrono::seconds(60));

// A launch file like config/launch/demo.yaml with readers:=2, with absolute paths, whose
// planner starts `planner_delay_s` after the others. A volatile topic's first samples go only
// to readers matched when they are written: the simulator (and the planner) wait for two
// readers on each topic they write, the recorder beside the logger or planner. Starting on
// the planner's arrival alone, once the recorder had had `planner_delay_s` to discover the
// simulator, lost the first episode's events now and then on a loaded machine.
// `planner` names a config in config/planners/; `publish_belief` passes --publish-belief true.
std::filesystem::path write_demo_launch_file(const std::filesystem::path& folder,
                                             double planner_delay_s = 1.0,
                                             const std::string& planner = "astar",
                                             bool publish_belief = false);

struct RecordedRun {
  int launch_status = -1;
  int record_status = -1;
  std::filesystem::path bag;      // the recording folder
  std::filesystem::path out_dir;  // the launch's --out (the logger's files)
  std::string launch_log, record_log;
};

// Starts `usv bag record -a RECORD_ARGS`, waits until its first file exists, runs `usv launch
// FILE ARGS --out OUT --domain D`, then stops the recorder with SIGINT once the launch has exited.
// A launch that fails while a node still waits for its peers (a discovery stall) runs once more
// on a fresh domain in WORK/second_try, saying so on stderr; the second try's run is returned.
RecordedRun record_launch(const std::filesystem::path& work,
                          const std::filesystem::path& launch_file,
                          const std::vector<std::string>& launch_args, int domain,
                          std::chrono::seconds timeout = std::chrono::seconds(120),
                          const std::vector<std::string>& record_args = {});

// The decoded recording.
struct Recording {
  // By ROS topic name ("/usv/state", also for files that name channels "rt/usv/state").
  std::map<std::string, std::vector<bag::Message>> messages;  // by topic, in log-time order
  std::map<std::string, std::string> types;                   // topic -> schema name
  std::map<std::string, std::string> encodings;               // topic -> schema encoding
  std::vector<usv_msgs::msg::EpisodeEvent> events;            // /usv/episode
  std::vector<usv_msgs::msg::UsvState> states;                // /usv/state
  std::vector<sensor_msgs::msg::NavSatFix> fixes;             // /usv/fix
  std::vector<eval::EpisodeRecord> episodes;                  // reassembled from events
  long long event_step_gaps = 0;                              // from EpisodeAssembler
  long long state_step_gaps = 0;  // UsvState steps not 0,1,2,... within an episode

  std::size_t count(const std::string& topic) const;
};

// Reads every file of a recording (folder or file). Throws on a bad file or undecodable sample.
Recording load_recording(const std::filesystem::path& bag);

}  // namespace usv::testing
