# usv_graph: the four nodes of the DDS graph as application objects (chart,
# radar simulator, planner, logger): each wires a core/planning object to its
# topics. The mains in nodes/ only parse arguments and run one of these.
add_library(usv_graph STATIC
  src/chart_app.cpp
  src/simulator_app.cpp
  src/planner_app.cpp
  src/logger_app.cpp
  src/episode_assembler.cpp
  src/world_from_scenario.cpp
  src/nav_sat_fix.cpp
  src/recorded_episodes.cpp)
target_include_directories(usv_graph PUBLIC include)
target_link_libraries(usv_graph PUBLIC usv_names usv_dds usv_scenario usv_planning usv_eval usv_chart_io usv_knowledge usv_geo)
# The recorded episodes (pictures from a recording) read MCAP files; the logger draws paths.png.
target_link_libraries(usv_graph PRIVATE usv_bag usv_pictures usv_route_export)
