# usv_chart_make: real charts of any coast from the GSHHG shoreline (GMT's grdlandmask)
# on a UTM grid of square cells, projected with GDAL/PROJ.
find_package(GDAL REQUIRED)
add_library(usv_chart_make STATIC src/gshhg_chart.cpp src/shoreline_tiles.cpp)
target_include_directories(usv_chart_make PUBLIC include)
target_link_libraries(usv_chart_make PRIVATE usv_geo usv_process GDAL::GDAL opencv_core opencv_imgcodecs)
