add_executable(eval_tests episode_record_test.cpp plan_status_test.cpp step_limit_test.cpp step_view_test.cpp suite_test.cpp
               paired_comparison_test.cpp)
target_link_libraries(eval_tests PRIVATE usv_eval GTest::gtest_main)
target_include_directories(eval_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(eval_tests PRIVATE USV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "eval." PROPERTIES LABELS unit)
