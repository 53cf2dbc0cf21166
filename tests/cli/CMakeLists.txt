add_executable(cli_tests args_test.cpp progress_test.cpp)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cli_tests PRIVATE usv_cli GTest::gtest_main)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "cli." PROPERTIES LABELS unit)
