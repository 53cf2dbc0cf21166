add_executable(process_tests child_test.cpp)
target_link_libraries(process_tests PRIVATE usv_process GTest::gtest_main)
target_include_directories(process_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(process_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
