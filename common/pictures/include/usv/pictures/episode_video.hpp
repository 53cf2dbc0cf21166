#pragma once
// An episode video for a person to watch: per step the chart with the path so far, the
// USV, its radar footprint (the radar radius) and, where the planner has them, its route
// and, in a second panel beside the chart, its belief map (cells no scan has shown are
// faded); a line above names the episode, the step and, at the end, the outcome.
//
// Written through OpenCV's VideoWriter (FFmpeg): MP4 with H.264 where the FFmpeg build
// has an encoder for it, else MPEG-4 part 2 (codec() says which).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "usv/core/belief_map.hpp"
#include "usv/core/grid.hpp"

namespace usv::pictures {

struct EpisodeFrame {
  int episode = 0;
  int step = 0;        // moves taken so far
  int step_limit = 0;  // 0: not known (not shown)
  core::Cell start, goal, usv;
  std::vector<core::Cell> trail;            // the cells visited so far, start first
  std::string outcome;                      // empty while the episode runs, else core::outcome_name
  const core::BeliefMap* belief = nullptr;  // the planner's memory, if it has one
  std::vector<core::Cell> route;            // the route the planner means to follow from here
};

// The largest video frame: H.264's largest level (6.2) holds 35,651,584 pixels a frame.
constexpr long long kMaxVideoFramePixels = 35'651'584;

struct VideoOptions {
  int pixels_per_cell = 0;  // 0: 5, fewer where a frame would pass kMaxVideoFramePixels
  double fps = 10.0;
  // An episode's last frame is held this many frames more, so its outcome can be read.
  int hold_frames = 10;
  double radar_range_m = 0.0;  // 0: no footprint drawn
  bool belief_panel = false;   // room for the belief map beside the chart
  std::string title;
};

class EpisodeVideo {
 public:
  // Opens `out` (its folder is made). Throws std::runtime_error naming the file when no
  // encoder opens it.
  EpisodeVideo(const core::Grid& chart, const std::filesystem::path& out,
               const VideoOptions& options);
  ~EpisodeVideo();
  EpisodeVideo(const EpisodeVideo&) = delete;
  EpisodeVideo& operator=(const EpisodeVideo&) = delete;

  // Draws and writes one frame; 1 + hold_frames of them when the frame has an outcome.
  void add(const EpisodeFrame& frame);
  // Finishes the file (the destructor does it too).
  void close();

  int frames() const;
  int width() const;
  int height() const;
  const std::string& codec() const;  // "avc1" or "mp4v"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Draws one frame as the video would and writes it as PNG (for looking at single frames
// and for tests). Throws std::runtime_error naming the file when it cannot be written.
void write_episode_frame_png(const core::Grid& chart, const EpisodeFrame& frame,
                             const VideoOptions& options, const std::filesystem::path& out);

}  // namespace usv::pictures
