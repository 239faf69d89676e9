<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS defaults for the nodes the launcher starts (FASTRTPS_DEFAULT_PROFILES_FILE).
     Only the writers' heartbeat period changes (Fast DDS: 3 s): a reader acknowledges a sample
     when a heartbeat reaches it, so with 3 s the plant's wait for the acknowledgment of its last
     outputs timed out (2 s) on /clock at the end of every run; with 0.1 s it returns within about
     0.1 s.  ROS QoS (reliability, durability, depth) still come from the nodes. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <data_writer profile_name="marine_default_writer" is_default_profile="true">
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
    </times>
  </data_writer>
</profiles>
