#pragma once
// Shared by the libFuzzer targets: the loaders under test read files by path, so each input
// is written to a file in a private folder (on /dev/shm when there is one, to keep the runs
// off the disk) before the loader is called.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace usv::fuzz {

// A folder of this process, made at the first input and removed at exit; libFuzzer's
// -fork/-jobs children each get their own. A run that ends normally (-max_total_time, -runs, a
// replay) leaves by exit(), which runs the destructor; a crash, a timeout or Ctrl-C leaves by
// _Exit, so the folder is made in USV_FUZZ_WORK_DIR when set, which tools/fuzz.sh removes.
class WorkDir {
 public:
  WorkDir() {
    std::string base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    if (const char* given = std::getenv("USV_FUZZ_WORK_DIR"); given && *given) base = given;
    std::string pattern = base + "/usv_fuzz_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    path_ = pattern;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& work_dir() {
  static const WorkDir dir;
  return dir.path();
}

inline std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = work_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
  return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A 4x3 chart (water with one rock) as chart.yaml + chart.pgm in work_dir(), for the
// formats that name a chart (scenarios, train configs).
inline void write_tiny_chart() {
  write_file("chart.pgm", std::string("P5\n4 3\n255\n") +
                              std::string("\xfe\xfe\xfe\xfe\xfe\x00\xfe\xfe\xfe\xfe\xfe\xfe", 12));
  write_file("chart.yaml",
             "image: chart.pgm\nresolution: 100\norigin: [0, 0, 0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

// scenario.yaml on the tiny chart, for the formats that name a scenario (train configs).
inline void write_tiny_scenario() {
  write_tiny_chart();
  write_file("scenario.yaml",
             "chart: chart.yaml\nepisodes: 2\nseed: 1\nstep_limit: 20\n"
             "start_goal:\n  mode: random\n  min_separation_m: 100\n");
}

}  // namespace usv::fuzz
