# usv_knowledge: what the planner knows. The true chart the USV moves on and the believed
# chart the planners get (known, partial with seeded perturbations, unknown), and the
# scenario's `knowledge:` block.
add_library(usv_knowledge STATIC src/knowledge.cpp src/knowledge_config.cpp)
target_include_directories(usv_knowledge PUBLIC include)
target_link_libraries(usv_knowledge PUBLIC usv_core usv_config)
