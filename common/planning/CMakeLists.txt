# usv_planning: the Planner interface, the registry that builds planners by type
# name from YAML, and the classical planners (A*, Dijkstra, greedy, D* Lite and its RouteCosts).
add_library(usv_planning STATIC
  src/planner.cpp
  src/grid_search.cpp
  src/route_planners.cpp
  src/greedy_planner.cpp
  src/route_costs.cpp
  src/dstar_lite.cpp
  src/registry.cpp)
target_include_directories(usv_planning PUBLIC include)
target_link_libraries(usv_planning PUBLIC usv_core usv_config)
