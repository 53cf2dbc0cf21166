<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS profiles of the usv-planning graph. Nodes ask for a profile by name; this
     file is compiled into the binaries and can be replaced with a node's - -qos FILE.
     Topic -> profile: see README "Topics". -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Every participant of the graph (nodes, recorder, player): discovery for processes
       that join at different times (a logger or recorder started late, a planner
       restarted). Fast DDS's default announces a new participant 5 times 100 ms apart,
       then every 3 s, so on a loaded machine a late joiner can wait for the next periodic
       announcement and miss a whole short run. More and closer announcements cost a little
       discovery traffic; README "Topics" has the measurement behind these values. -->
  <participant profile_name="usv_participant">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>10</sec><nanosec>0</nanosec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          <initialAnnouncements>
            <count>10</count>
            <period><sec>0</sec><nanosec>50000000</nanosec></period>
          </initialAnnouncements>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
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
  <!-- What the planner believes (belief map, per-step route: the planner node with
       publish_belief on): latched as the chart, but a history of 100, not 1: a reliable
       KEEP_LAST writer drops its oldest sample when the history is full, acknowledged or
       not, and with depth 1 a recorder on a loaded machine missed a step's route (the video
       test, bag.RecordedBeliefDemo). A late joiner gets the last 100, newest last, and
       draws the newest. 100 maps of a 170 x 82 chart are 1.4 MB of writer memory. -->
  <data_writer profile_name="usv_view_writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <!-- Lockstep topics (state, radar, cmd): one step in flight at a time.
       Transient local: the simulator sends a step once its writer has matched the
       planner's reader, but the reader side may match a moment later, and a volatile
       reader drops whatever was written before it matched, so under load the planner
       never saw step 0 and the run stalled.
       A transient-local reader gets the step it missed. The writers keep the last 1000
       samples: a reliable KEEP_LAST writer drops its oldest sample when the history is
       full, acknowledged or not, so a second reader that falls behind (a recorder on a
       busy machine) lost what it had not yet got (README "Topics" has the measurement). -->
  <data_writer profile_name="usv_lockstep_writer">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <!-- Readers keep as much: a planner respawned in the middle of an episode replays the
       episode's steps from the simulator's history before it answers the pending one. -->
  <data_reader profile_name="usv_lockstep_reader">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
  <!-- Episode events: every one must reach the logger, also a logger respawned after a
       crash. Transient local, so the new logger gets what the simulator wrote while there
       was none (and what the old one received but had not written yet: it skips episodes
       its files already hold). The writer keeps the last 2000 events: on a reliable
       KEEP_LAST writer an unacknowledged sample can be overwritten, so the simulator
       (with a logger) waits at the end of each episode until its events are acknowledged.
       A history of 20000 events stalled the simulator for good when a logger joined late
       after 6000 events (2 of 2 runs, loaded machine). -->
  <data_writer profile_name="usv_events_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
      <resourceLimitsQos>
        <max_samples>2000</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>2000</max_samples_per_instance>
        <allocated_samples>1000</allocated_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="usv_events_reader">
    <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
  <!-- A reliable stream without history for late joiners (what /usv/episode was before
       respawn made it transient local): the recorder records it as it comes and does not
       re-seed it into each file of a split recording. -->
  <data_writer profile_name="usv_stream_writer">
    <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
  </data_writer>
  <data_reader profile_name="usv_stream_reader">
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
