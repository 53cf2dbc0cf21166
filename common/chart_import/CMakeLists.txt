# usv_chart_import: charts from rasters, vectors and S-57 ENC cells read through GDAL/OGR,
# on chart_make's UTM grid of square cells.
find_package(GDAL REQUIRED)
add_library(usv_chart_import STATIC src/chart_import.cpp)
target_include_directories(usv_chart_import PUBLIC include)
target_link_libraries(usv_chart_import PUBLIC usv_chart_make PRIVATE GDAL::GDAL)
