# usv_dds: participant and node helpers over Fast DDS, QoS profiles by name, typed
# writers and readers, /rosout logging, and message <-> core conversions.
set(qos_xml "${CMAKE_SOURCE_DIR}/config/qos/usv_qos.xml")
set(qos_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_qos.cpp")
# The profiles are compiled in so a node runs from any folder; regenerated when the
# XML changes.
add_custom_command(
  OUTPUT "${qos_cpp}"
  COMMAND ${CMAKE_COMMAND} -DIN=${qos_xml} -DOUT=${qos_cpp} -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_qos.cmake"
  DEPENDS "${qos_xml}" "${CMAKE_CURRENT_SOURCE_DIR}/embed_qos.cmake")
add_library(usv_dds STATIC
  src/domain.cpp
  src/node.cpp
  src/qos.cpp
  src/rosout.cpp
  src/conversions.cpp
  src/shutdown.cpp
  "${qos_cpp}")
target_include_directories(usv_dds PUBLIC include)
target_link_libraries(usv_dds PUBLIC usv_idl usv_core fastrtps fastcdr Threads::Threads)
