// Linked into every binary of an avx2 or avx512 build (cmake/UsvSimd.cmake). Such a binary
// would die of SIGILL at its first AVX2, FMA or AVX-512 instruction on an older CPU, which
// tells the user nothing; this stops it first with what to do instead. It runs as an early
// constructor (priority 101: before the program's own static initialisers) and is compiled
// for the x86-64 baseline itself.
#include <unistd.h>

#include <cstring>

namespace {

void refuse(const char* message) {
  const ssize_t ignored = write(STDERR_FILENO, message, std::strlen(message));
  (void)ignored;
  _exit(1);
}

__attribute__((constructor(101))) void require_the_build_s_instructions() {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    refuse("usv-planning: this binary was built with USV_SIMD=" USV_SIMD_NAME
           " (AVX2 and FMA instructions), but this CPU lacks them; rebuild with: "
           "cmake -S . -B build -DUSV_SIMD=sse2\n");
  }
#if USV_CPU_CHECK_AVX512
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bw") ||
      !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl")) {
    refuse(
        "usv-planning: this binary was built with USV_SIMD=avx512 (AVX-512 F, BW, DQ and VL), "
        "but this CPU lacks them; rebuild with: cmake -S . -B build -DUSV_SIMD=avx2\n");
  }
#endif
}

}  // namespace
