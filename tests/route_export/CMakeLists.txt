find_package(GDAL REQUIRED)
add_executable(route_export_tests path_export_test.cpp)
# GDAL directly too: the tests read the files back through GDAL's GPX and GeoJSON drivers.
target_link_libraries(route_export_tests PRIVATE usv_route_export GDAL::GDAL GTest::gtest_main)
target_include_directories(route_export_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(route_export_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "route_export." PROPERTIES LABELS unit)
