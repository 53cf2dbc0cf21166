# One libFuzzer target per input format (see fuzz/README.md).
function(usv_input_fuzzer name)
  usv_fuzz_target(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../support")
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

usv_input_fuzzer(fuzz_chart usv_chart_io)
usv_input_fuzzer(fuzz_scenario usv_scenario usv_chart_io usv_geo)
usv_input_fuzzer(fuzz_launch usv_launch)
usv_input_fuzzer(fuzz_planner_config usv_rl)
usv_input_fuzzer(fuzz_train_config usv_rl)
usv_input_fuzzer(fuzz_model_file usv_nn)
usv_input_fuzzer(fuzz_cdr usv_bag usv_dds)
