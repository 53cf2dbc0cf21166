# One folder a library, each with one job (see README "Layout"). A library's folder
# holds its own CMakeLists.txt; it is picked up here in dependency order.
set(USV_COMMON_LIBS cli names config core process archipelago knowledge chart_io pictures geo scenario planning nn parallel rl dds keystore eval route_export chart_make chart_import graph bag launch)
foreach(lib IN LISTS USV_COMMON_LIBS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
    add_subdirectory(${lib})
  endif()
endforeach()
