add_executable(graph_tests episode_assembler_test.cpp nav_sat_fix_test.cpp)
target_link_libraries(graph_tests PRIVATE usv_graph GTest::gtest_main)
gtest_discover_tests(graph_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "graph." PROPERTIES LABELS unit)
