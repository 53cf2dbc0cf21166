# usv_process: starting a child process (own process group, clean signal state, output to
# a pipe or a file, extra environment) and waiting for it; used by the launcher, the
# integration-test harness and the recording benchmark.
add_library(usv_process STATIC src/child.cpp)
target_include_directories(usv_process PUBLIC include)
