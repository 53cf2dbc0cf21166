# usv_scenario: the YAML description of a run (chart, episode rules, rewards, how
# starts and goals are chosen) and the seeded source of each episode's start/goal.
add_library(usv_scenario STATIC src/scenario.cpp src/episode_source.cpp src/no_go_zones.cpp)
target_include_directories(usv_scenario PUBLIC include)
target_link_libraries(usv_scenario PUBLIC usv_core usv_config usv_knowledge PRIVATE usv_chart_io usv_geo)
