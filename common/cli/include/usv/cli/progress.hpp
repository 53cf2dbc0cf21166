#pragma once
// A progress bar for long work on a terminal; plain periodic lines otherwise (logs,
// CI), so redirected output stays readable.
#include <chrono>
#include <cstdio>
#include <string>

namespace usv::cli {

class ProgressBar {
 public:
  // total: units of work (steps, episodes); label: what they are.
  ProgressBar(long long total, std::string label, std::FILE* out = stderr);
  // Reports `done` units finished, with an extra text (e.g. "return -12.3").
  void update(long long done, const std::string& extra = "");
  void finish(const std::string& extra = "");
  bool interactive() const { return interactive_; }

 private:
  void draw(long long done, const std::string& extra, bool final_line);
  long long total_;
  std::string label_;
  std::FILE* out_;
  bool interactive_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace usv::cli
