add_library(usv_nn
  src/activations.cpp
  src/adam.cpp
  src/architecture.cpp
  src/clip.cpp
  src/conv2d.cpp
  src/distributions.cpp
  src/gradient_check.cpp
  src/heap.cpp
  src/init.cpp
  src/linear.cpp
  src/losses.cpp
  src/model_file.cpp
  src/reshape.cpp
  src/safetensors.cpp
  src/sequential.cpp
  src/network.cpp
)
add_library(usv::nn ALIAS usv_nn)
target_include_directories(usv_nn PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(usv_nn PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(usv_nn PUBLIC cxx_std_17)
