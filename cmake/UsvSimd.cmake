# Vector instructions for the network code. Eigen's matrix products are most of the
# training time, and with AVX2 + FMA the PPO update runs about 1.7x faster than with the
# x86-64 baseline (SSE2). USV_SIMD picks the instruction set for every target:
#   auto  (default) avx2 when the building machine has AVX2 and FMA, else sse2
#   avx2  AVX2 + FMA (the binaries need a CPU that has them)
#   avx512  AVX-512 F/BW/DQ/VL + AVX2 + FMA: Eigen's products run 16 floats wide, and the
#         generalists' PPO update runs about 1.2x faster than avx2 here (common/rl/README.md).
#         Opt-in, not what auto picks: the shipped models and the READMEs' figures were
#         made by avx2 builds, and an avx2 build on any CPU reproduces them bit for bit.
#   sse2  the x86-64 baseline: binaries run on any x86-64 CPU
# On other processors (aarch64, ...) every choice means the compiler's default ("default").
# Model bytes depend on it: FMA rounds a*b+c once, so an avx2 build and an sse2 build
# train different (equally valid) bytes from the same seed. The shipped model and the
# READMEs' tables were made by an avx2 build. Within one build the same seed gives the
# same bytes. The choice is printed at configure time and written into summary.json by
# `usv train` (build.simd). An avx2 binary started on a CPU without AVX2 or FMA stops
# with a message naming USV_SIMD (cmake/cpu_check.cpp) instead of dying of SIGILL.
set(USV_SIMD "auto" CACHE STRING "Vector instructions: auto, avx2, avx512 or sse2")
set_property(CACHE USV_SIMD PROPERTY STRINGS auto avx2 avx512 sse2)

if(NOT USV_SIMD MATCHES "^(auto|avx2|avx512|sse2)$")
  message(FATAL_ERROR "USV_SIMD must be auto, avx2, avx512 or sse2, got '${USV_SIMD}'")
endif()
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(usv_simd_chosen "default")
elseif(USV_SIMD STREQUAL "auto")
  set(usv_simd_chosen "sse2")
  if(NOT CMAKE_CROSSCOMPILING)
    try_run(usv_avx2_run usv_avx2_compiled "${CMAKE_BINARY_DIR}/usv_simd_probe"
            SOURCES "${CMAKE_CURRENT_LIST_DIR}/simd_probe.cpp")
    if(usv_avx2_compiled AND usv_avx2_run EQUAL 0)
      set(usv_simd_chosen "avx2")
    endif()
  endif()
else()
  set(usv_simd_chosen "${USV_SIMD}")
endif()

add_compile_definitions(USV_SIMD_NAME="${usv_simd_chosen}")
if(usv_simd_chosen MATCHES "^avx")
  add_compile_options(-mavx2 -mfma)
  if(usv_simd_chosen STREQUAL "avx512")
    # GCC 12 warns "may be used uninitialized" inside its own AVX-512 intrinsics headers
    # wherever Eigen uses them (hundreds of lines, none about our code).
    add_compile_options(-mavx512f -mavx512bw -mavx512dq -mavx512vl -Wno-maybe-uninitialized)
  endif()
  # Linked into every target defined after this point; its check runs before any code
  # that might use the new instructions, so it is itself compiled for the baseline.
  add_library(usv_cpu_check OBJECT "${CMAKE_CURRENT_LIST_DIR}/cpu_check.cpp")
  target_compile_options(usv_cpu_check PRIVATE -mno-avx -mno-avx2 -mno-fma -mno-avx512f)
  target_compile_definitions(usv_cpu_check PRIVATE
                             USV_CPU_CHECK_AVX512=$<STREQUAL:${usv_simd_chosen},avx512>)
  link_libraries(usv_cpu_check)
endif()
message(STATUS "usv: vector instructions ${usv_simd_chosen} (USV_SIMD=${USV_SIMD})")
