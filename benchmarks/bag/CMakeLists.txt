add_executable(bench_mcap_writer bench_mcap_writer.cpp)
target_link_libraries(bench_mcap_writer PRIVATE usv_bag_mcap)

# End to end through `usv bag record` / `usv bag play` over DDS.
add_executable(bench_record bench_record.cpp)
target_link_libraries(bench_record PRIVATE usv_bag)
add_dependencies(bench_record usv)

# Diagnostic only (see the file): LD_PRELOAD it into bench_record to measure the cost of the
# gettid syscall in Debian's assert-enabled libfastrtps. Linked into nothing.
add_library(bench_tid_cache SHARED tid_cache_preload.cpp)
set_target_properties(bench_tid_cache PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench_record bench_tid_cache)
