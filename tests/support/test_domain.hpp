#pragma once
// DDS domains for tests that run in parallel (ctest -j): each test process claims domains
// that no other process on this machine holds, by locking <tmp>/usv-test-domain-<id>.lock
// (flock; the lock goes when the process exits, killed or not). Domains derived from the
// pid collided: with domain = (pid * k + offset) mod n, two tests started a few pids apart
// shared a domain and saw each other's samples (a recovery test read two sequence-0
// messages; a publisher waited for a second recorder's acknowledgements).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace usv::testing {

// The domain this process uses for `key` (a small number naming one graph of the test):
// the same key gives the same domain within the process, different keys different ones.
inline int claim_domain(int key = 0) {
  static std::mutex mutex;
  static std::map<int, int> claimed;
  std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = claimed.find(key); it != claimed.end()) return it->second;
  // Fast DDS's ports are 7400 + 250 * domain + ..., so domains stop at 232.
  constexpr int kFirst = 1, kLast = 232, kSpan = kLast - kFirst + 1;
  const int start = static_cast<int>(::getpid() % kSpan);  // spreads the first tries
  const auto dir = std::filesystem::temp_directory_path();
  for (int i = 0; i < kSpan; ++i) {
    const int domain = kFirst + (start + i) % kSpan;
    const std::string path = (dir / ("usv-test-domain-" + std::to_string(domain) + ".lock")).string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      claimed[key] = domain;  // fd stays open: the lock lasts as long as this process
      return domain;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain for tests in 1..232");
}

}  // namespace usv::testing
