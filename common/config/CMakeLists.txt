# usv_config: typed, validated reading of YAML settings with errors that name the
# file, the key and the bad value.
add_library(usv_config STATIC src/config_node.cpp)
target_include_directories(usv_config PUBLIC include)
target_link_libraries(usv_config PUBLIC yaml-cpp)
