add_executable(bench_env bench_env.cpp)
target_link_libraries(bench_env PRIVATE usv_core usv_chart_io usv_scenario)
