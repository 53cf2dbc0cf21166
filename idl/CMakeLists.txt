# All message types, compiled by fastddsgen at build time into one library.
usv_generate_idl(
  TARGET usv_idl
  IDL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  FILES
    builtin_interfaces/msg/Time.idl
    rosgraph_msgs/msg/Clock.idl
    std_msgs/msg/Header.idl
    geometry_msgs/msg/Point.idl
    geometry_msgs/msg/Quaternion.idl
    geometry_msgs/msg/Pose.idl
    geometry_msgs/msg/PoseStamped.idl
    nav_msgs/msg/MapMetaData.idl
    nav_msgs/msg/OccupancyGrid.idl
    nav_msgs/msg/Path.idl
    rcl_interfaces/msg/Log.idl
    sensor_msgs/msg/NavSatStatus.idl
    sensor_msgs/msg/NavSatFix.idl
    usv_msgs/msg/UsvState.idl
    usv_msgs/msg/RadarScan.idl
    usv_msgs/msg/MoveCommand.idl
    usv_msgs/msg/EpisodeEvent.idl)
