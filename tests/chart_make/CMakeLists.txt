add_executable(chart_make_tests gshhg_chart_test.cpp)
target_link_libraries(chart_make_tests PRIVATE usv_chart_make usv_chart_io usv_geo usv_process GTest::gtest_main)
target_include_directories(chart_make_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(chart_make_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "chart_make." PROPERTIES LABELS unit)
