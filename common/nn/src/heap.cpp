#include "usv/nn/heap.hpp"

#include <cstdlib>  // defines __GLIBC__ under glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace usv::nn {

void keep_freed_buffers_in_heap() {
#if defined(__GLIBC__)
  // Both are hints: mallopt returns 0 for a value it refuses, and the defaults still work.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

}  // namespace usv::nn
