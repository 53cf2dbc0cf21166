#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "usv/bag/play_progress.hpp"

namespace usv::bag {

// Playback faster or slower than a million times is a typo, not a replay (a rate of 1e-300
// overflowed the schedule and played everything at once).
constexpr double kMinRate = 1e-6, kMaxRate = 1e6;
// No sample is scheduled more than this far ahead (~31 years), whatever its log time.
constexpr double kMaxWaitS = 1e9;
// /clock at less than 0.1 Hz is no clock to follow, and past 10 kHz its thread does nothing but
// publish (1e9 Hz busy-looped a core); rosbag2's default, like ours, is 40 Hz.
constexpr double kMinClockHz = 0.1, kMaxClockHz = 1e4;

struct PlayerOptions {
  std::vector<std::string> files;  // played in order (a split recording's files)
  double rate = 1.0;               // kMinRate..kMaxRate
  bool loop = false;
  std::set<std::string> topics;  // DDS or ROS names; empty (and no include_regex): every topic
  // rosbag2's -e and -x: also the topics matching include_regex, none matching exclude_regex
  // (ECMAScript, searched in the DDS and the ROS name).
  std::string include_regex, exclude_regex;
  double start_offset_s = 0;     // skip this much of the recording
  // Play only this much of the recording after the offset (each pass of a loop); < 0: all.
  double playback_duration_s = -1;
  // A recorded topic played under another name, rosbag2's --remap FROM:=TO (DDS or ROS
  // names). `topics` and the files name topics as recorded; `wait_for_match` and the stats
  // as played. Each FROM must be a topic of the files, and no two topics may be played on one.
  std::map<std::string, std::string> remap;
  bool clock = false;            // publish rosgraph_msgs/Clock on rt/clock
  double clock_hz = 40;          // kMinClockHz..kMaxClockHz
  double delay_s = 0;  // wait this long after creating the writers
  // Before playing, wait until each of these topics' writer has a matched reader.
  std::vector<std::string> wait_for_match;
  double wait_timeout_s = 10;
  // Before the first sample: wait until discovery has been quiet this long (no new participant,
  // no new reader of a played topic), so readers that exist when play starts, and readers that
  // a recorder creates on seeing our writers, are there; then until each discovered reader has
  // matched its writer. Both within `discovery_timeout_s`; past it, a warning and play.
  double discovery_settle_s = 1.0;
  double discovery_timeout_s = 10;
  // At the end: wait up to `ack_timeout_s` until every matched reliable reader acknowledged
  // every sample (rosbag2's --wait-for-all-acked, here the default).
  bool wait_for_acks = true;
  double ack_timeout_s = 10;
  int domain_id = 0;
  // Called on the playing thread after each timed sample and at the end of each pass; it
  // must return quickly (a progress bar that redraws when due).
  std::function<void(const PlayProgress&)> on_progress;
};

// A reliable topic whose readers had not acknowledged every sample when play ended.
struct UnacknowledgedTopic {
  std::string topic;
  std::uint64_t written = 0;  // samples written on it
  int readers = 0;            // matched readers at the end
};

struct PlayStats {
  std::uint64_t published = 0;
  std::uint64_t failed = 0;            // DataWriter::write() refused the sample
  std::uint64_t latched_primed = 0;    // latched samples from before the start offset
  double mean_abs_timing_error_s = 0;  // |actual - scheduled| publish time, over timed messages
  double max_abs_timing_error_s = 0;
  std::map<std::string, std::uint64_t> failed_by_topic;  // write() refusals, by topic
  // Discovered readers not matched when play started, by topic (0 when every one matched).
  std::map<std::string, int> unmatched_at_start;
  std::vector<UnacknowledgedTopic> unacknowledged;  // with wait_for_acks
  double settle_s = 0;                              // time spent waiting for discovery
  // With loop: a pass published no message of its window (an empty bag, or a start offset
  // and duration, or topics, that leave nothing), so play stopped after it.
  bool nothing_to_loop = false;
};

// Replays MCAP files onto DDS, like `ros2 bag play`: each channel gets a pass-through writer
// under its recorded `dds_type_name` and QoS (channel metadata), publishing the recorded bytes
// at their log-time spacing divided by `rate`. A latched (transient local) topic is republished
// latched; with a start offset, its last sample before the offset is published first, so late
// joiners and the offset both still see it.
class Player {
 public:
  // Opens the files and creates the participant and writers. Throws McapError for a bad file,
  // std::runtime_error for DDS failures or a wait_for_match topic that is not in the files.
  explicit Player(PlayerOptions options);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  // Waits for discovery (discovery_settle_s), plays (and loops) until done or stop(), then waits
  // for reliable readers' acknowledgements (wait_for_acks). Returns false if a wait_for_match
  // topic never matched; stats() says what was not delivered.
  bool run();
  void stop();
  const PlayStats& stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace usv::bag
