// Diagnostic for bench_record only; linked into nothing. Debian's libfastrtps 2.9.1 is built
// with CMAKE_BUILD_TYPE=None (fastrtps-dynamic-targets-none.cmake), so without NDEBUG: every
// WriterProxy accessor asserts that the caller holds the reader's mutex, and
// WriterProxy::get_thread_id() asks the kernel for the thread id (syscall(SYS_gettid)) each
// time. A reliable reader makes ~8 such calls per received sample (perf stat), at ~1.1 us per
// syscall on this VM. Preloading this library, which answers from a per-thread cache, shows
// what the recorder costs without them:
//   LD_PRELOAD=build/bin/libbench_tid_cache.so build/bin/bench_record --quick
// Not for production use: a process that fork()s without exec() would keep the parent's
// cached id in the child, and the assertions would then fail.
#include <sys/syscall.h>
#include <unistd.h>

namespace eprosima::fastrtps::rtps {

class WriterProxy {
 public:
  int get_thread_id() const;
};

int WriterProxy::get_thread_id() const {
  static thread_local const int tid = static_cast<int>(syscall(SYS_gettid));
  return tid;
}

}  // namespace eprosima::fastrtps::rtps
