add_executable(bench_nn bench_nn.cpp)
target_link_libraries(bench_nn PRIVATE usv_nn)
