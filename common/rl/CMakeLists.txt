# usv_rl: learning planners. The observation encoder shared by training and the
# `policy` planner, vectorised envs, PPO, training runs with their output files.
add_library(usv_rl STATIC
  src/observation.cpp
  src/vec_env.cpp
  src/ppo_math.cpp
  src/ppo.cpp
  src/train_config.cpp
  src/summary.cpp
  src/curve.cpp
  src/training_run.cpp
  src/policy_planner.cpp
  src/learner.cpp
  src/dqn.cpp
  src/sac.cpp
  src/off_policy_loop.cpp)
target_include_directories(usv_rl PUBLIC include)
target_link_libraries(usv_rl
  PUBLIC usv_core usv_config usv_scenario usv_planning usv_knowledge usv_archipelago usv_nn usv_parallel
         nlohmann_json::nlohmann_json
  PRIVATE usv_chart_io Threads::Threads opencv_core opencv_imgproc opencv_imgcodecs)
