# usv_geo: where a chart's cells are on Earth (lat/lon, UTM through GDAL/PROJ), and the
# files that carry paths to chartplotters and GIS (GeoJSON, GPX).
find_package(GDAL REQUIRED)
add_library(usv_geo STATIC src/geo_reference.cpp src/path_export.cpp)
target_include_directories(usv_geo PUBLIC include)
target_link_libraries(usv_geo PUBLIC usv_chart_io usv_core usv_eval PRIVATE GDAL::GDAL)
