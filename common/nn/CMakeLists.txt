add_library(usv_nn
  activations.cpp
  adam.cpp
  architecture.cpp
  clip.cpp
  conv2d.cpp
  distributions.cpp
  gradient_check.cpp
  init.cpp
  linear.cpp
  losses.cpp
  model_file.cpp
  reshape.cpp
  safetensors.cpp
  sequential.cpp
  network.cpp
)
add_library(usv::nn ALIAS usv_nn)
# Headers are included as "nn/<name>.hpp".
target_include_directories(usv_nn PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(usv_nn PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(usv_nn PUBLIC cxx_std_17)
