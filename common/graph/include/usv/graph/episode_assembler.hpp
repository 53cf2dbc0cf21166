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
  // Returns the finished episode when `event` ends one, unless its first event received
  // was not step 0 (a logger that joined late): that one is counted as incomplete.
  std::optional<eval::EpisodeRecord> add(const usv_msgs::msg::EpisodeEvent& event);
  // Step numbers that were missing or repeated (lockstep must have none).
  long long gaps() const { return gaps_; }
  long long incomplete() const { return incomplete_; }

 private:
  struct Partial {
    eval::EpisodeRecord record;
    std::uint32_t next_step = 0;
    bool from_step_0 = true;
  };
  std::map<std::uint32_t, Partial> open_;
  long long gaps_ = 0;
  long long incomplete_ = 0;
};

}  // namespace usv::graph
