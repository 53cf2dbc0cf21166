// Why this file exists: Debian's libfastrtps 2.9.1 is built without NDEBUG
// (CMAKE_BUILD_TYPE=None, see fastrtps-dynamic-targets-none.cmake). Every WriterProxy accessor
// then asserts that the calling thread holds the reader's mutex, and gets the calling thread's
// id for that from WriterProxy::get_thread_id(), a gettid system call each time: ~9 calls per
// sample a reliable reader receives (strace), 1.2-2.5 us each on a paravirtualised VM, which
// halved the rate at which any of our processes could receive small samples.
//
// This file defines that one member function again, answering from a per-thread cache. Linked
// into an executable, the definition interposes on the library's (the dynamic linker looks in
// the executable first), so the library's assertions still run, against the same id. Upstream's
// Release build has neither the assertions nor the calls.
//
// Guards: common/dds/CMakeLists.txt compiles it only against a shared Fast DDS 2.9 (the
// version whose function this matches: `int get_thread_id() const`), and the CMake option
// USV_FASTDDS_THREAD_ID_CACHE turns it off. USV_FASTDDS_THREAD_ID_CACHE=0 in the environment
// makes it ask the kernel every time, as the library does, to measure the difference.
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

#include "usv/dds/thread_id_cache.hpp"

namespace {

// A forked child's thread has a new id but a copy of its parent's thread-local cache: each
// fork bumps the generation, and a cache from an older generation is refreshed.
std::atomic<unsigned> fork_generation{1};

const bool cache_enabled = [] {
  const char* v = std::getenv("USV_FASTDDS_THREAD_ID_CACHE");
  pthread_atfork(nullptr, nullptr, [] { fork_generation.fetch_add(1, std::memory_order_relaxed); });
  return !(v != nullptr && std::strcmp(v, "0") == 0);
}();

int kernel_thread_id() { return static_cast<int>(syscall(SYS_gettid)); }

}  // namespace

namespace usv::dds {

int cached_thread_id() {
  struct Cache {
    unsigned generation = 0;
    int id = 0;
  };
  static thread_local Cache cache;
  const unsigned generation = fork_generation.load(std::memory_order_relaxed);
  if (cache.generation != generation) {
    cache.id = kernel_thread_id();
    cache.generation = generation;
  }
  return cache.id;
}

bool thread_id_cache_enabled() { return cache_enabled; }

}  // namespace usv::dds

// The library's class, declared with only the member defined here (its header is not installed).
namespace eprosima::fastrtps::rtps {

class WriterProxy {
 public:
  int get_thread_id() const;
};

int WriterProxy::get_thread_id() const {
  return cache_enabled ? usv::dds::cached_thread_id() : kernel_thread_id();
}

}  // namespace eprosima::fastrtps::rtps
