# Tests of common/dds that need no running graph.
if(TARGET usv_fastdds_thread_id_cache)
  add_executable(dds_thread_id_cache_test thread_id_cache_test.cpp)
  target_link_libraries(dds_thread_id_cache_test PRIVATE usv_dds GTest::gtest_main ${CMAKE_DL_LIBS})
  target_include_directories(dds_thread_id_cache_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  gtest_discover_tests(dds_thread_id_cache_test DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "dds." PROPERTIES LABELS unit)
endif()

if(TARGET usv_fastdds_security_match_lock)
  add_executable(dds_security_match_lock_test security_match_lock_test.cpp)
  target_link_libraries(dds_security_match_lock_test PRIVATE usv_dds usv_keystore GTest::gtest_main ${CMAKE_DL_LIBS})
  target_include_directories(dds_security_match_lock_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  gtest_discover_tests(dds_security_match_lock_test DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "dds." PROPERTIES LABELS unit)
endif()

add_executable(dds_tests checked_type_test.cpp node_test.cpp qos_test.cpp shutdown_test.cpp stale_shared_memory_test.cpp
                         topic_names_test.cpp transport_test.cpp)
target_link_libraries(dds_tests PRIVATE usv_dds usv_names GTest::gtest_main)
target_include_directories(dds_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(dds_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "dds." PROPERTIES LABELS unit)
