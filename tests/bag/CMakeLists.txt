# Tests of common/bag. Unit tests are fast; the Node.js check (integration) needs node and npm
# and installs its pinned packages into the build tree once.
add_executable(bag_mcap_test mcap_test.cpp)
target_link_libraries(bag_mcap_test PRIVATE usv_bag_mcap GTest::gtest_main)
gtest_discover_tests(bag_mcap_test PROPERTIES LABELS unit)

add_executable(bag_mcap_mutation_test mcap_mutation_test.cpp)
target_link_libraries(bag_mcap_mutation_test PRIVATE usv_bag_mcap GTest::gtest_main)
gtest_discover_tests(bag_mcap_mutation_test PROPERTIES LABELS unit)
