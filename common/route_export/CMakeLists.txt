# usv_route_export: the paths of a usv eval run in the files chartplotters and GIS tools
# open (GeoJSON, GPX 1.1 routes), in lat/lon through the chart's geo reference.
add_library(usv_route_export STATIC src/path_export.cpp)
target_include_directories(usv_route_export PUBLIC include)
target_link_libraries(usv_route_export PUBLIC usv_geo usv_eval nlohmann_json::nlohmann_json)
