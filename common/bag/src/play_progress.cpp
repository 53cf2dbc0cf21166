#include "usv/bag/play_progress.hpp"

#include <unistd.h>

#include <string>

namespace usv::bag {

PlaybackProgressLine::PlaybackProgressLine(std::FILE* out)
    : PlaybackProgressLine(out, isatty(fileno(out)) != 0) {}

void PlaybackProgressLine::update(const PlayProgress& p) {
  last_ = p;
  if (p.pass_done) {
    draw("DONE", true);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  const auto every = terminal_ ? std::chrono::milliseconds(333) : std::chrono::milliseconds(10000);
  if (drawn_ && now - last_draw_ < every) return;
  last_draw_ = now;
  draw("RUNNING", false);
}

void PlaybackProgressLine::end() {
  if (drawn_ && !last_.pass_done) draw("STOPPED", true);
}

void PlaybackProgressLine::draw(const char* state, bool final_line) {
  drawn_ = true;
  char duration[64];
  if (last_.total_s > 0)
    std::snprintf(duration, sizeof duration, "%.3f/%.3f s", last_.played_s, last_.total_s);
  else
    std::snprintf(duration, sizeof duration, "%.3f s", last_.played_s);
  const std::string pass = last_.pass > 1 ? "  pass " + std::to_string(last_.pass) : "";
  std::fprintf(out_, "%s[%s]  Bag Time %.6f  Duration %s%s%s", terminal_ ? "\r" : "", state,
               static_cast<double>(last_.log_time) / 1e9, duration, pass.c_str(),
               terminal_ ? "\x1b[K" : "");
  if (final_line || !terminal_) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace usv::bag
