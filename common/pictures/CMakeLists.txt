# usv_pictures: pictures for people to look at: a chart with paths (PNG), the true
# against the believed chart (PNG), episode videos (MP4). Charts are loaded by
# usv_chart_io; this library only draws them.
add_library(usv_pictures STATIC src/chart_render.cpp src/chart_draw.cpp src/episode_video.cpp src/knowledge_png.cpp)
target_include_directories(usv_pictures PUBLIC include)
target_link_libraries(usv_pictures PUBLIC usv_core usv_chart_io PRIVATE usv_geo usv_knowledge opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
