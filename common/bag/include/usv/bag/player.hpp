#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace usv::bag {

struct PlayerOptions {
  std::vector<std::string> files;  // played in order (a split recording's files)
  double rate = 1.0;               // > 0
  bool loop = false;
  std::set<std::string> topics;  // DDS or ROS names; empty: every topic
  double start_offset_s = 0;     // skip this much of the recording
  bool clock = false;            // publish rosgraph_msgs/Clock on rt/clock
  double clock_hz = 40;
  double delay_s = 0;  // wait this long after creating the writers
  // Before playing, wait until each of these topics' writer has a matched reader.
  std::vector<std::string> wait_for_match;
  double wait_timeout_s = 10;
  int domain_id = 0;
};

struct PlayStats {
  std::uint64_t published = 0;
  std::uint64_t failed = 0;            // DataWriter::write() refused the sample
  std::uint64_t latched_primed = 0;    // latched samples from before the start offset
  double mean_abs_timing_error_s = 0;  // |actual - scheduled| publish time, over timed messages
  double max_abs_timing_error_s = 0;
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

  // Plays (and loops) until done or stop(); waits for reliable readers' acknowledgements at the
  // end. Returns false if a wait_for_match topic never matched.
  bool run();
  void stop();
  const PlayStats& stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace usv::bag
