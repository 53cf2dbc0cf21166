add_executable(usv_nn_tests
  activations_test.cpp
  adam_test.cpp
  architecture_test.cpp
  conv2d_test.cpp
  distributions_test.cpp
  gradient_check_test.cpp
  heap_test.cpp
  init_test.cpp
  linear_test.cpp
  losses_test.cpp
  model_file_test.cpp
  network_test.cpp
  safetensors_test.cpp
)
target_link_libraries(usv_nn_tests PRIVATE usv_nn GTest::gtest_main Threads::Threads)
target_compile_definitions(usv_nn_tests PRIVATE
  USV_NN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The "nn." prefix lets `ctest -R nn` select this library's tests.
gtest_discover_tests(usv_nn_tests DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} TEST_PREFIX "nn." PROPERTIES LABELS unit)
target_include_directories(usv_nn_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
