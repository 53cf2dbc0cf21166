add_executable(names_tests names_test.cpp)
target_link_libraries(names_tests PRIVATE usv_names GTest::gtest_main)
gtest_discover_tests(names_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
