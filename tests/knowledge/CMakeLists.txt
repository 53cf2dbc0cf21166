add_executable(knowledge_tests knowledge_test.cpp)
target_link_libraries(knowledge_tests PRIVATE usv_knowledge usv_chart_io usv_scenario GTest::gtest_main)
target_include_directories(knowledge_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(knowledge_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS unit)
