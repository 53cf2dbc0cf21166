# usv_core: the environment, once. Chart grid, cells, moves, radar image, reward,
# episode and start/goal sampling. No DDS, no file formats, no YAML: the simulator
# node, `usv eval` and the trainers all drive this one library.
add_library(usv_core STATIC
  src/grid.cpp
  src/actions.cpp
  src/motion.cpp
  src/radar.cpp
  src/reward.cpp
  src/episode.cpp
  src/components.cpp
  src/sampling.cpp
  src/rng.cpp
  src/belief_map.cpp)
target_include_directories(usv_core PUBLIC include)
set_target_properties(usv_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
