# usv_config: typed, validated reading of YAML settings with errors that name the
# file, the key and the bad value; parameter tables that declare each setting once.
add_library(usv_config STATIC src/config_node.cpp src/param_table.cpp)
target_include_directories(usv_config PUBLIC include)
target_link_libraries(usv_config PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
