#pragma once
// Rebuilds finished episodes from the stream of /usv/episode events, as the logger
// node and the recording checks need them: the path is the start plus every cell a
// successful move reached, exactly as core::Episode keeps it.
#include <functional>
#include <map>
#include <optional>

#include "usv/eval/episode_record.hpp"
#include "usv_msgs/msg/EpisodeEvent.h"

namespace usv::graph {

class EpisodeAssembler {
 public:
  // Returns the finished episode when `event` ends one.
  std::optional<eval::EpisodeRecord> add(const usv_msgs::msg::EpisodeEvent& event);
  // Step numbers that were missing or repeated (lockstep must have none).
  long long gaps() const { return gaps_; }

 private:
  struct Partial {
    eval::EpisodeRecord record;
    std::uint32_t next_step = 0;
  };
  std::map<std::uint32_t, Partial> open_;
  long long gaps_ = 0;
};

}  // namespace usv::graph
