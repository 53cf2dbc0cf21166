cmake_minimum_required(VERSION 3.22)
project(usv_planning VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

option(USV_BUILD_TESTS "Build the unit and integration tests" ON)
option(USV_BUILD_BENCHMARKS "Build the benchmarks" ON)
# Sanitizers for every target of the project (tools/sanitize.sh): "address,undefined" or
# "thread". Fast DDS, OpenCV and the other Debian libraries stay uninstrumented.
set(USV_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined | thread | empty")
# libFuzzer targets in fuzz/ (tools/fuzz.sh); clang only. Every library is built with
# coverage hooks and ASan + UBSan, so the fuzzers see inside the parsers they drive.
option(USV_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(USV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "USV_FUZZ needs clang: CC=clang CXX=clang++ cmake -DUSV_FUZZ=ON ...")
  endif()
  if(USV_SANITIZE STREQUAL "")
    set(USV_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  elseif(NOT USV_SANITIZE STREQUAL "address,undefined")
    message(FATAL_ERROR "USV_FUZZ builds with USV_SANITIZE=address,undefined, not '${USV_SANITIZE}'")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(NOT USV_SANITIZE STREQUAL "")
  if(NOT USV_SANITIZE MATCHES "^(address,undefined|address|undefined|thread)$")
    message(FATAL_ERROR "USV_SANITIZE='${USV_SANITIZE}': expected address,undefined or thread")
  endif()
  # Debug information comes from the build type (tools/sanitize.sh: RelWithDebInfo).
  add_compile_options(-fsanitize=${USV_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${USV_SANITIZE})
  message(STATUS "Sanitizers: ${USV_SANITIZE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(FastDdsIdl)
include(UsvSimd)

find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
# Optional: data-parallel training (mpirun -np N usv train, common/parallel). Without it
# every run is one process.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  message(STATUS "MPI found: data-parallel training (mpirun -np N usv train) enabled")
else()
  message(STATUS "MPI not found (Debian: libopenmpi-dev): usv train runs as one process")
endif()

# Warnings apply to our own code only (generated IDL code opts out).
add_compile_options(-Wall -Wextra -Wpedantic)

if(USV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Every test binary lists its tests when it is linked (gtest_discover_tests). CMake allows
  # 5 s for that; a sanitized binary linking OpenCV and GDAL took longer at a load of 50
  # (chart_io_tests under ASan), which failed the build. 60 s costs nothing when idle.
  set(USV_GTEST_DISCOVERY_TIMEOUT 60 CACHE STRING "Seconds a test binary may take to list its tests")
endif()

foreach(dir idl common nodes tools tests benchmarks fuzz)
  if(dir STREQUAL "tests" AND NOT USV_BUILD_TESTS)
    continue()
  endif()
  if(dir STREQUAL "benchmarks" AND NOT USV_BUILD_BENCHMARKS)
    continue()
  endif()
  if(dir STREQUAL "fuzz" AND NOT USV_FUZZ)
    continue()
  endif()
  # Where the project's shipped data lives, so the tools, tests and benchmarks run from
  # any working directory. Not for idl/, common/ and nodes/: an absolute path in their
  # flags would make every checkout recompile them instead of sharing a compiler cache.
  if(dir STREQUAL "tools" OR dir STREQUAL "fuzz")
    add_compile_definitions(USV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
  if(EXISTS "${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
