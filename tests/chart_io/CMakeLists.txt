add_executable(chart_io_tests chart_info_test.cpp chart_loader_test.cpp)
target_link_libraries(chart_io_tests PRIVATE usv_chart_io opencv_core opencv_imgcodecs GTest::gtest_main)
target_include_directories(chart_io_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(chart_io_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
