add_executable(config_tests config_node_test.cpp param_table_test.cpp)
target_link_libraries(config_tests PRIVATE usv_config GTest::gtest_main)
target_include_directories(config_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(config_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "config." PROPERTIES LABELS unit)
