# usv_geo: where a chart's cells are on Earth: cell centres to lat/lon and back, on degree
# grids and on UTM grids through GDAL/PROJ.
find_package(GDAL REQUIRED)
add_library(usv_geo STATIC src/geo_reference.cpp)
target_include_directories(usv_geo PUBLIC include)
target_link_libraries(usv_geo PUBLIC usv_chart_io usv_core PRIVATE GDAL::GDAL)
