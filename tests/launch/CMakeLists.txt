add_executable(launch_tests launch_file_test.cpp launcher_test.cpp)
target_link_libraries(launch_tests PRIVATE usv_launch GTest::gtest_main)
target_include_directories(launch_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(launch_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
