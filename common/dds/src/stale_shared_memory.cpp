#include "usv/dds/stale_shared_memory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace usv::dds {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// True if no process holds the flock() on `lock_file` (we take it and let it go).
bool lock_is_free(const std::filesystem::path& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // also releases the lock
  return free;
}

// The files under `dir` that some process under `proc` maps (its /proc/<pid>/maps names
// them; a mapping of a file since removed ends in " (deleted)" and is not the current file).
std::set<std::string> mapped_files(const std::filesystem::path& proc,
                                   const std::filesystem::path& dir) {
  std::set<std::string> out;
  const std::string prefix = dir.string() + "/";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(proc, ec)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() ||
        !std::all_of(pid.begin(), pid.end(), [](unsigned char c) { return std::isdigit(c); }))
      continue;
    std::ifstream maps(entry.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const std::size_t at = line.find(prefix);
      if (at == std::string::npos || ends_with(line, " (deleted)")) continue;
      out.insert(line.substr(at));
    }
  }
  return out;
}

// n of "fastrtps_port<n>_el", or -1.
int port_of_lock(const std::string& name) {
  const std::string head = "fastrtps_port", tail = "_el";
  if (name.rfind(head, 0) != 0 || !ends_with(name, tail) ||
      name.size() <= head.size() + tail.size())
    return -1;
  const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (digits.size() > 5 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
    return -1;
  return std::stoi(digits);
}

}  // namespace

ZombiePorts clean_zombie_ports(const std::filesystem::path& dir, std::chrono::seconds min_age,
                               const std::filesystem::path& proc) {
  ZombiePorts result;
  std::error_code ec;
  std::vector<std::pair<int, std::filesystem::path>> zombies;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const int port = port_of_lock(entry.path().filename().string());
    if (port < 0) continue;
    const auto written = std::filesystem::last_write_time(entry.path(), ec);
    if (ec || now - written < min_age || !lock_is_free(entry.path())) continue;
    zombies.emplace_back(port, entry.path());
  }
  if (zombies.empty()) return result;
  const std::set<std::string> mapped = mapped_files(proc, dir);
  for (const auto& [port, lock] : zombies) {
    const std::string base = "fastrtps_port" + std::to_string(port);
    if (mapped.count((dir / base).string()) > 0) {
      result.still_mapped.push_back(port);
      continue;
    }
    std::filesystem::remove(dir / base, ec);
    std::filesystem::remove(dir / ("sem." + base + "_mutex"), ec);
    std::filesystem::remove(lock, ec);
    ++result.removed;
  }
  std::sort(result.still_mapped.begin(), result.still_mapped.end());
  return result;
}

bool is_port_of_domain(int port, int domain_id) {
  const int first = 7400 + 250 * domain_id;
  return port >= first && port < first + 250;
}

int remove_stale_shared_memory(const std::filesystem::path& dir, std::chrono::seconds min_age) {
  std::error_code ec;
  std::vector<std::filesystem::path> locks;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    // Participant segments only; ports (fastrtps_port<n>) are clean_zombie_ports' job.
    if (name.rfind("fastrtps_", 0) == 0 && name.rfind("fastrtps_port", 0) != 0 &&
        ends_with(name, "_el")) {
      locks.push_back(entry.path());
    }
  }
  const auto now = std::filesystem::file_time_type::clock::now();
  int removed = 0;
  for (const auto& lock : locks) {
    const auto written = std::filesystem::last_write_time(lock, ec);
    if (ec || now - written < min_age || !lock_is_free(lock)) continue;
    const std::string base =
        lock.filename().string().substr(0, lock.filename().string().size() - 3);
    std::filesystem::remove(dir / base, ec);
    std::filesystem::remove(lock, ec);
    ++removed;
  }
  return removed;
}

}  // namespace usv::dds
