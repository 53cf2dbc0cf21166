#pragma once
// A node that waits for its peers (a chart, matched readers) says so once when it starts to
// wait; StillWaiting says when to say it again, with what is still missing, so a graph that
// stalls (a peer not started, a secured pair that never authenticated) names the missing
// match in its log instead of waiting in silence until someone stops it.
#include <chrono>
#include <optional>

namespace usv::graph {

class StillWaiting {
 public:
  static constexpr std::chrono::seconds kEvery{10};

  // The whole seconds waited when a report is due (every kEvery), otherwise nothing.
  std::optional<long long> due() {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return std::nullopt;
    next_ += kEvery;
    return std::chrono::duration_cast<std::chrono::seconds>(now - began_).count();
  }

 private:
  std::chrono::steady_clock::time_point began_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point next_ = began_ + kEvery;
};

}  // namespace usv::graph
