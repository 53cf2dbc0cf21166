# libFuzzer target for the MCAP reader (see fuzz/CMakeLists.txt).
usv_fuzz_target(fuzz_mcap_reader fuzz_mcap_reader.cpp)
target_link_libraries(fuzz_mcap_reader PRIVATE usv_bag_mcap)

add_executable(fuzz_mcap_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_mcap_make_seeds PRIVATE usv_bag_mcap)
