add_executable(bench_mcap_writer bench_mcap_writer.cpp)
target_link_libraries(bench_mcap_writer PRIVATE usv_bag_mcap)

# End to end through `usv bag record` / `usv bag play` over DDS.
add_executable(bench_record bench_record.cpp)
target_link_libraries(bench_record PRIVATE usv_bag usv_dds usv_process)
add_dependencies(bench_record usv)
