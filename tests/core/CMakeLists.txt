add_executable(core_tests belief_map_test.cpp grid_test.cpp motion_test.cpp radar_test.cpp reward_test.cpp episode_test.cpp sampling_test.cpp percentile_test.cpp)
target_link_libraries(core_tests PRIVATE usv_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
