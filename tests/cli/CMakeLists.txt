add_executable(cli_tests args_test.cpp progress_test.cpp)
target_link_libraries(cli_tests PRIVATE usv_cli GTest::gtest_main)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." PROPERTIES LABELS unit)
