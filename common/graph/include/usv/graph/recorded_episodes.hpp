#pragma once
// The episodes of a recording (`usv bag record`), read back for pictures: every
// /usv/episode event reassembled into episode records as the logger does, and the
// radar radius the simulator used (from /usv/radar).
#include <string>
#include <vector>

#include "usv/eval/episode_record.hpp"

namespace usv::graph {

struct RecordedEpisodes {
  std::vector<eval::EpisodeRecord> episodes;  // finished episodes, in the order they ended
  double radar_range_m = 0.0;                 // 0 when the recording holds no /usv/radar
  long long incomplete = 0;                   // episodes whose first recorded step was not 0
  long long step_gaps = 0;                    // missing or repeated steps
};

// Reads a recording folder or one .mcap file. Throws std::runtime_error naming the file
// for a file that cannot be read, a sample that does not decode, or a recording without
// a /usv/episode channel.
RecordedEpisodes read_recorded_episodes(const std::string& bag);

}  // namespace usv::graph
