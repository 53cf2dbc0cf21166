<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS profiles of the usv-planning graph. Nodes ask for a profile by name; this
     file is compiled into the binaries and can be replaced with a node's - -qos FILE.
     Topic -> profile: see README "Topics". -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Every writer sends heartbeats every 50 ms (the default is 3 s), so readers
       acknowledge, and repair a lost sample, within tens of milliseconds. -->
  <!-- Latched topics (chart, goal, plan): late joiners get the last sample. -->
  <data_writer profile_name="usv_latched_writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="usv_latched_reader">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
  <!-- Lockstep topics (state, radar, cmd): one step in flight at a time. -->
  <data_writer profile_name="usv_lockstep_writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="usv_lockstep_reader">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
  </data_reader>
  <!-- Episode events: every one must reach the logger, so nothing is overwritten. -->
  <data_writer profile_name="usv_events_writer">
    <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="usv_events_reader">
    <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
  </data_reader>
  <!-- /rosout, as ROS 2 sets it up: reliable, transient local, depth 1000. -->
  <data_writer profile_name="usv_rosout_writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="usv_rosout_reader">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
</profiles>
