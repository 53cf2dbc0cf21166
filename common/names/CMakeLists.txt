# usv_names: ROS 2 names for the graph's topics: namespaces (/usv, /usv1, ...), their
# validation, remapping, and the --ros-args -r __ns:=/usv1 form of the command line.
# No DDS here, so the launcher checks a launch file's namespaces without Fast DDS.
add_library(usv_names STATIC src/names.cpp)
target_include_directories(usv_names PUBLIC include)
