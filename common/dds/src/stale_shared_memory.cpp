#include "usv/dds/stale_shared_memory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace usv::dds {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// True if no process holds the flock() on `lock_file` (we take it and let it go).
bool lock_is_free(const std::filesystem::path& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // also releases the lock
  return free;
}

}  // namespace

int remove_stale_shared_memory(const std::filesystem::path& dir, std::chrono::seconds min_age) {
  std::error_code ec;
  std::vector<std::filesystem::path> locks;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    // Participant segments only. Ports (fastrtps_port<n>) are reused by number, and Fast DDS
    // itself resets a port whose listener is gone when it opens it again; other live
    // participants may still hold a port's semaphore.
    if (name.rfind("fastrtps_", 0) == 0 && name.rfind("fastrtps_port", 0) != 0 && ends_with(name, "_el")) {
      locks.push_back(entry.path());
    }
  }
  const auto now = std::filesystem::file_time_type::clock::now();
  int removed = 0;
  for (const auto& lock : locks) {
    const auto written = std::filesystem::last_write_time(lock, ec);
    if (ec || now - written < min_age || !lock_is_free(lock)) continue;
    const std::string base = lock.filename().string().substr(0, lock.filename().string().size() - 3);
    std::filesystem::remove(dir / base, ec);
    std::filesystem::remove(lock, ec);
    ++removed;
  }
  return removed;
}

}  // namespace usv::dds
