add_executable(geo_tests geo_reference_test.cpp)
target_link_libraries(geo_tests PRIVATE usv_geo usv_chart_io GTest::gtest_main)
target_include_directories(geo_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(geo_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "geo." PROPERTIES LABELS unit)
