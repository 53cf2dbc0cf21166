add_executable(usv_rl_tests
  belief_observation_test.cpp
  checkpoint_test.cpp
  curve_test.cpp
  learning_test.cpp
  observation_test.cpp
  policy_planner_test.cpp
  dqn_test.cpp
  ppo_math_test.cpp
  sac_test.cpp
  train_config_test.cpp
  training_warnings_test.cpp
  vec_env_test.cpp)
target_link_libraries(usv_rl_tests PRIVATE usv_rl usv_chart_io usv_eval opencv_core opencv_imgcodecs GTest::gtest_main Threads::Threads)
target_include_directories(usv_rl_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The "rl." prefix lets `ctest -R rl` select this library's tests.
gtest_discover_tests(usv_rl_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "rl." PROPERTIES LABELS unit)
