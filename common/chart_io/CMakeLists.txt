# usv_chart_io: map_server chart YAML + image loading, the geo block and chart facts
# (usv chart info). Pictures of charts are usv_pictures' job (common/pictures).
add_library(usv_chart_io STATIC src/chart_loader.cpp src/chart_info.cpp)
target_include_directories(usv_chart_io PUBLIC include)
target_link_libraries(usv_chart_io PUBLIC usv_core usv_config nlohmann_json::nlohmann_json PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
