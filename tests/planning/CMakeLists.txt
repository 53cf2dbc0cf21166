add_executable(planning_tests grid_search_test.cpp planners_test.cpp dstar_lite_test.cpp)
target_link_libraries(planning_tests PRIVATE usv_planning usv_eval GTest::gtest_main)
target_include_directories(planning_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(planning_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
