# usv_bag_mcap: MCAP file writer, reader, recovery, info and the topic filter; no DDS.
find_package(PkgConfig REQUIRED)
pkg_check_modules(USV_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(USV_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)  # CRC-32 only

add_library(usv_bag_mcap STATIC
  src/crc32.cpp
  src/compression.cpp
  src/mcap_io.cpp
  src/records.cpp
  src/mcap_writer.cpp
  src/record_reader.cpp
  src/mcap_reader.cpp
  src/bag_tools.cpp
  src/topic_filter.cpp
  src/channel_qos.cpp)
target_include_directories(usv_bag_mcap PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                        PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src"
                                        # topic_names.hpp only (header-only, no Fast DDS): ROS topic names.
                                        "${PROJECT_SOURCE_DIR}/common/dds/include")
target_link_libraries(usv_bag_mcap PRIVATE PkgConfig::USV_ZSTD PkgConfig::USV_LZ4 ZLIB::ZLIB)
target_compile_features(usv_bag_mcap PUBLIC cxx_std_17)
set_target_properties(usv_bag_mcap PROPERTIES POSITION_INDEPENDENT_CODE ON)

# usv_bag_recording: the recorder's parts that need no DDS: the sample queue with its file thread,
# and the split writer (split policy, latched samples re-seeded into each file, metadata.yaml),
# which writes through an interface that tests fake; and `usv bag convert`, which writes rosbag2's
# record into its file as the split writer does. Internal headers in src/.
add_library(usv_bag_recording STATIC
  src/sample_queue.cpp
  src/split_writer.cpp
  src/rosbag2_metadata.cpp
  src/bag_convert.cpp)
target_include_directories(usv_bag_recording PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                           # topic_names.hpp only (header-only, no Fast DDS): ROS topic names.
                           PRIVATE "${PROJECT_SOURCE_DIR}/common/dds/include")
target_link_libraries(usv_bag_recording PUBLIC usv_bag_mcap Threads::Threads)

# usv_bag: the DDS side of recording: pass-through type, recorder, player, and the omgidl
# schema texts of idl/ (embedded at build time, regenerated when an IDL file changes).
file(GLOB_RECURSE usv_bag_idl_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/idl/*.idl")
set(usv_bag_idl_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_idl.cpp")
add_custom_command(
  OUTPUT "${usv_bag_idl_cpp}"
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/idl -DOUT=${usv_bag_idl_cpp}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake"
  DEPENDS ${usv_bag_idl_files} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_idl.cmake")
add_library(usv_bag STATIC
  src/passthrough_type.cpp
  src/idl_schemas.cpp
  src/topic_subscriber.cpp
  src/recorder.cpp
  src/recorder_qos.cpp
  src/player.cpp
  src/play_progress.cpp
  "${usv_bag_idl_cpp}")
target_include_directories(usv_bag PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(usv_bag PUBLIC usv_bag_mcap fastrtps fastcdr Threads::Threads
                       PRIVATE usv_bag_recording)
# use_fast_discovery(): the same participant discovery settings as the graph nodes.
target_link_libraries(usv_bag PRIVATE usv_dds)
