# tests/ mirrors common/: one folder of unit tests per library, plus integration/ and
# tools/ (the Python statistics behind the README's 3-seed tables).
# Labels: every test gets "unit" or "integration"; long ones also "slow", which the
# default test command (tools/test.sh) leaves out.
file(GLOB children RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT children)
foreach(child IN LISTS children)
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${child}"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt")
    add_subdirectory(${child})
  endif()
endforeach()
