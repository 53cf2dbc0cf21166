# Keystores made by usv_keystore, read back by usv_dds's security properties (no graph).
add_executable(keystore_tests keystore_test.cpp)
target_link_libraries(keystore_tests PRIVATE usv_keystore usv_dds GTest::gtest_main)
target_include_directories(keystore_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(keystore_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "security." PROPERTIES LABELS unit)
