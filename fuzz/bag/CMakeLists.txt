# libFuzzer target for the MCAP reader (clang only; configured with -DUSV_BUILD_FUZZ=ON).
add_executable(fuzz_mcap_reader fuzz_mcap_reader.cpp)
target_link_libraries(fuzz_mcap_reader PRIVATE usv_bag_mcap)
target_compile_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer,address,undefined -g)
target_link_options(fuzz_mcap_reader PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_mcap_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_mcap_make_seeds PRIVATE usv_bag_mcap)
