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
  src/stale_shared_memory.cpp
  src/transport.cpp
  src/security.cpp
  src/peer_watch.cpp
  "${qos_cpp}")
target_include_directories(usv_dds PUBLIC include)
# libcrypto checks an enclave's files before Fast DDS reads them (security.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(usv_dds PUBLIC usv_idl usv_core fastrtps fastcdr Threads::Threads PRIVATE OpenSSL::Crypto)

# Debian's Fast DDS is built without NDEBUG, and its reliable readers then make ~9 gettid
# system calls per received sample; src/fastdds_thread_id_cache.cpp says why and how this
# answers them from a per-thread cache instead. Only for the shared Fast DDS 2.9 whose
# function it matches. The object (not a static library member, which nothing would pull in)
# goes into every executable linked with usv_dds.
option(USV_FASTDDS_THREAD_ID_CACHE "Answer Fast DDS 2.9's debug-build thread-id calls from a cache" ON)
get_target_property(usv_fastrtps_type fastrtps TYPE)
if(USV_FASTDDS_THREAD_ID_CACHE AND fastrtps_VERSION VERSION_GREATER_EQUAL 2.9
   AND fastrtps_VERSION VERSION_LESS 2.10 AND usv_fastrtps_type STREQUAL "SHARED_LIBRARY")
  add_library(usv_fastdds_thread_id_cache OBJECT src/fastdds_thread_id_cache.cpp)
  target_include_directories(usv_fastdds_thread_id_cache PUBLIC include)
  target_link_libraries(usv_dds INTERFACE "$<TARGET_OBJECTS:usv_fastdds_thread_id_cache>")
  add_dependencies(usv_dds usv_fastdds_thread_id_cache)  # a link item does not order the build
  target_compile_definitions(usv_dds PUBLIC USV_HAS_FASTDDS_THREAD_ID_CACHE)
  message(STATUS "usv: Fast DDS ${fastrtps_VERSION}: thread-id cache on (USV_FASTDDS_THREAD_ID_CACHE)")
else()
  message(STATUS "usv: Fast DDS ${fastrtps_VERSION} (${usv_fastrtps_type}): thread-id cache off")
endif()

# Fast DDS 2.9 fills the proxies of a newly discovered participant's handshake and key-exchange
# endpoints in shared members without a lock, and two participants discovered at once on two
# receive threads can then leave a pair that never authenticates (README "Security");
# src/fastdds_security_match_lock.cpp serialises those two functions. Fixed upstream in 2.10.
option(USV_FASTDDS_SECURITY_MATCH_LOCK "Serialise Fast DDS 2.9's security builtin-endpoint matching" ON)
if(USV_FASTDDS_SECURITY_MATCH_LOCK AND fastrtps_VERSION VERSION_GREATER_EQUAL 2.9
   AND fastrtps_VERSION VERSION_LESS 2.10 AND usv_fastrtps_type STREQUAL "SHARED_LIBRARY")
  add_library(usv_fastdds_security_match_lock OBJECT src/fastdds_security_match_lock.cpp)
  target_include_directories(usv_fastdds_security_match_lock PUBLIC include)
  target_link_libraries(usv_dds INTERFACE "$<TARGET_OBJECTS:usv_fastdds_security_match_lock>" ${CMAKE_DL_LIBS})
  add_dependencies(usv_dds usv_fastdds_security_match_lock)
  target_compile_definitions(usv_dds PUBLIC USV_HAS_FASTDDS_SECURITY_MATCH_LOCK)
  message(STATUS "usv: Fast DDS ${fastrtps_VERSION}: security match lock on (USV_FASTDDS_SECURITY_MATCH_LOCK)")
else()
  message(STATUS "usv: Fast DDS ${fastrtps_VERSION} (${usv_fastrtps_type}): security match lock off")
endif()
