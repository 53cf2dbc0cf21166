add_executable(scenario_tests scenario_test.cpp)
target_link_libraries(scenario_tests PRIVATE usv_scenario usv_chart_io usv_geo GTest::gtest_main)
target_include_directories(scenario_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
