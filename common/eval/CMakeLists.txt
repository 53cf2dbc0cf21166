# usv_eval: runs episodes in process (a planner called directly), and the episode
# records, summary and JSON that `usv eval` and the logger node both write.
add_library(usv_eval STATIC src/episode_record.cpp src/evaluation.cpp src/suite.cpp
            src/paired_comparison.cpp)
target_include_directories(usv_eval PUBLIC include)
target_link_libraries(usv_eval PUBLIC usv_core usv_scenario usv_planning usv_knowledge nlohmann_json::nlohmann_json)
