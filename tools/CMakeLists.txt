# The `usv` command: one file per verb under tools/usv/.
add_executable(usv
  usv/main.cpp
  usv/cmd_eval.cpp
  usv/cmd_bag.cpp
  usv/cmd_launch.cpp
  usv/cmd_train.cpp
  usv/cmd_chart.cpp
  usv/cmd_chart_generate.cpp
  usv/cmd_knowledge.cpp
  usv/cmd_suite.cpp
  usv/cmd_planners.cpp
  usv/cmd_security.cpp)
target_link_libraries(usv PRIVATE usv_cli usv_eval usv_chart_io usv_pictures usv_planning usv_scenario usv_knowledge usv_launch usv_bag usv_bag_recording usv_dds usv_keystore usv_rl usv_graph)
target_link_libraries(usv PRIVATE usv_archipelago usv_chart_make usv_chart_import usv_geo usv_route_export opencv_core opencv_imgcodecs)
