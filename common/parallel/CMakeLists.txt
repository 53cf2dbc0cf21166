# usv_parallel: data-parallel training over MPI (gradient all-reduce), or a world of one
# process when the build has no MPI or mpirun did not start the process.
add_library(usv_parallel STATIC src/data_parallel.cpp)
target_include_directories(usv_parallel PUBLIC include)
target_link_libraries(usv_parallel PUBLIC usv_nn)
if(MPI_CXX_FOUND)
  target_compile_definitions(usv_parallel PRIVATE USV_WITH_MPI)
  target_link_libraries(usv_parallel PRIVATE MPI::MPI_CXX)
endif()
