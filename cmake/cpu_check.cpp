// Linked into every binary of an avx2 build (cmake/UsvSimd.cmake). Such a binary would
// die of SIGILL at its first AVX2 or FMA instruction on an older CPU, which tells the user
// nothing; this stops it first with what to do instead. It runs as an early constructor
// (priority 101: before the program's own static initialisers) and is compiled for the
// x86-64 baseline itself.
#include <unistd.h>

#include <cstring>

namespace {

__attribute__((constructor(101))) void require_avx2_and_fma() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return;
  const char* message =
      "usv-planning: this binary was built with USV_SIMD=avx2 (AVX2 and FMA instructions), "
      "but this CPU lacks them; rebuild with: cmake -S . -B build -DUSV_SIMD=sse2\n";
  const ssize_t ignored = write(STDERR_FILENO, message, std::strlen(message));
  (void)ignored;
  _exit(1);
}

}  // namespace
