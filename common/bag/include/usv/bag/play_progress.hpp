#pragma once
// Where `usv bag play` is, and rosbag2's playback progress line that shows it.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace usv::bag {

// Where playback is: the log time of the sample just published, and the seconds of the
// recording played in this pass (from the start offset) of how many it holds past it
// (total_s 0 when a file has no summary to say).
struct PlayProgress {
  std::uint64_t log_time = 0;  // ns, the recording's clock
  double played_s = 0;
  double total_s = 0;
  int pass = 1;  // counts the passes of --loop
  bool pass_done = false;
};

// rosbag2's playback progress line ("[RUNNING]  Bag Time ...  Duration played/total"): on a
// terminal redrawn in place three times a second, rosbag2's default rate; otherwise (a log) a
// line every ten seconds, as cli::ProgressBar writes, and one at the end of each pass.
class PlaybackProgressLine {
 public:
  explicit PlaybackProgressLine(std::FILE* out);
  // The same, a terminal or not as told (tests).
  PlaybackProgressLine(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}

  void update(const PlayProgress& p);
  // After the player returns: a pass it left unfinished (stopped by a signal) ends as STOPPED.
  void end();

 private:
  void draw(const char* state, bool final_line);

  std::FILE* out_;
  bool terminal_;
  bool drawn_ = false;
  PlayProgress last_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace usv::bag
