# One short main per node: parse arguments, build the app object, run it.
foreach(node chart radar_sim planner logger)
  add_executable(usv_${node}_node ${node}_node.cpp)
  target_link_libraries(usv_${node}_node PRIVATE usv_graph usv_cli)
endforeach()
# The planner node runs trained policies too.
target_link_libraries(usv_planner_node PRIVATE usv_rl)
