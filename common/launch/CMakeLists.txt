# usv_launch: launch files (YAML, with ROS-launch-like substitutions) and the
# process supervisor that runs a graph of nodes as child processes.
add_library(usv_launch STATIC src/launch_file.cpp src/launcher.cpp)
target_include_directories(usv_launch PUBLIC include)
target_link_libraries(usv_launch PUBLIC usv_config PRIVATE usv_process usv_names)
