#include "usv/nn/heap.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace usv::nn {
namespace {

// Under a sanitizer, malloc is the sanitizer's own and glibc's counters do not move.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define USV_TEST_OWN_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define USV_TEST_OWN_MALLOC 1
#endif

#if defined(__GLIBC__) && !defined(USV_TEST_OWN_MALLOC)
// ctest runs every test in its own process, so each starts with glibc's defaults.
constexpr std::size_t kConvColumns = 8 << 20;  // a generalist conv's im2col buffer at 512

std::size_t mapped_blocks_while_holding(std::size_t bytes) {
  // volatile, so that the compiler cannot drop a malloc whose result is only freed.
  void* volatile block = std::malloc(bytes);
  static_cast<char*>(block)[0] = 1;
  const std::size_t mapped = mallinfo2().hblks;
  std::free(block);
  return mapped;
}

TEST(Heap, ByDefaultGlibcMapsAnEightMegabyteBufferOfItsOwn) {
  const std::size_t before = mallinfo2().hblks;
  EXPECT_EQ(mapped_blocks_while_holding(kConvColumns), before + 1);
}

TEST(Heap, KeptFreedBuffersServeAnEightMegabyteBufferFromTheHeap) {
  keep_freed_buffers_in_heap();
  const std::size_t before = mallinfo2().hblks;
  EXPECT_EQ(mapped_blocks_while_holding(kConvColumns), before);
  // Freed, it stays in the heap for the next buffer of that size.
  const std::size_t heap_before = mallinfo2().arena;
  EXPECT_EQ(mapped_blocks_while_holding(kConvColumns), before);
  EXPECT_EQ(mallinfo2().arena, heap_before);
}
#endif

}  // namespace
}  // namespace usv::nn
