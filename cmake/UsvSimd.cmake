# Vector instructions for the network code. Eigen's matrix products are most of the
# training time, and with AVX2 + FMA the PPO update runs about 1.1-1.3x faster than with
# the x86-64 baseline (SSE2). USV_SIMD picks the instruction set for every target:
#   sse2  (default) the x86-64 baseline: binaries run on any x86-64 CPU, and every
#         trained model and figure in the READMEs comes out byte for byte as shipped
#   avx2  AVX2 + FMA (the binaries need a CPU that has them)
#   auto  avx2 when the building machine has AVX2 and FMA, else sse2
# Model bytes depend on it: FMA rounds a*b+c once, so an avx2 build and an sse2 build
# train different (equally valid) bytes from the same seed. Within one build the same
# seed and thread count still give the same bytes. The choice is printed at configure
# time and written into summary.json by `usv train` (build.simd).
set(USV_SIMD "sse2" CACHE STRING "Vector instructions: sse2, avx2 or auto")
set_property(CACHE USV_SIMD PROPERTY STRINGS sse2 avx2 auto)

set(USV_SIMD_FLAGS "")
set(usv_simd_chosen "sse2")
if(USV_SIMD STREQUAL "avx2")
  set(usv_simd_chosen "avx2")
elseif(USV_SIMD STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
    try_run(usv_avx2_run usv_avx2_compiled "${CMAKE_BINARY_DIR}/usv_simd_probe"
            SOURCES "${CMAKE_CURRENT_LIST_DIR}/simd_probe.cpp")
    if(usv_avx2_compiled AND usv_avx2_run EQUAL 0)
      set(usv_simd_chosen "avx2")
    endif()
  endif()
elseif(NOT USV_SIMD STREQUAL "sse2")
  message(FATAL_ERROR "USV_SIMD must be sse2, avx2 or auto, got '${USV_SIMD}'")
endif()
if(usv_simd_chosen STREQUAL "avx2")
  add_compile_options(-mavx2 -mfma)
endif()
add_compile_definitions(USV_SIMD_NAME="${usv_simd_chosen}")
message(STATUS "usv: vector instructions ${usv_simd_chosen} (USV_SIMD=${USV_SIMD})")
