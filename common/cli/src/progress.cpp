#include "usv/cli/progress.hpp"

#include <unistd.h>

#include <algorithm>

namespace usv::cli {

ProgressBar::ProgressBar(long long total, std::string label, std::FILE* out)
    : total_(std::max(1LL, total)),
      label_(std::move(label)),
      out_(out),
      interactive_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::hours(1)) {}

void ProgressBar::update(long long done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  // A terminal redraws ten times a second; a log gets a line every ten seconds.
  const auto every = interactive_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(10000);
  if (now - last_draw_ < every) return;
  last_draw_ = now;
  draw(done, extra, false);
}

void ProgressBar::finish(const std::string& extra) {
  if (finished_) return;
  finished_ = true;
  draw(total_, extra, true);
}

void ProgressBar::draw(long long done, const std::string& extra, bool final_line) {
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = std::min(1.0, static_cast<double>(done) / total_);
  const double rate = secs > 0 ? done / secs : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  if (interactive_) {
    const int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '-');
    std::fprintf(out_, "\r[%s] %3.0f%% %lld/%lld %s  %.0f %s/s  ETA %.0fs  %s\x1b[K", bar.c_str(),
                 100 * frac, done, total_, label_.c_str(), rate, label_.c_str(), eta, extra.c_str());
    if (final_line) std::fprintf(out_, "\n");
  } else {
    std::fprintf(out_, "%3.0f%% %lld/%lld %s  %.0f %s/s  ETA %.0fs  %s\n", 100 * frac, done, total_,
                 label_.c_str(), rate, label_.c_str(), eta, extra.c_str());
  }
  std::fflush(out_);
}

}  // namespace usv::cli
