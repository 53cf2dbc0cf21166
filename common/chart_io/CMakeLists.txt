# usv_chart_io: map_server chart YAML + image loading, and drawing charts with
# paths, or true against believed charts, to PNG; episode videos (MP4).
add_library(usv_chart_io STATIC src/chart_loader.cpp src/chart_info.cpp src/chart_render.cpp src/chart_draw.cpp
  src/episode_video.cpp src/knowledge_png.cpp)
target_include_directories(usv_chart_io PUBLIC include)
target_link_libraries(usv_chart_io PUBLIC usv_core usv_config nlohmann_json::nlohmann_json PRIVATE usv_knowledge opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
