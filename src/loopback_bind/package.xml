<?xml version="1.0"?>
<package format="2">
  <name>loopback_bind</name>
  <version>0.1.0</version>
  <description>LD_PRELOAD library that keeps roscpp's servers on the graph's loopback address (ROS_HOSTNAME / ROS_IP in 127.0.0.0/8).</description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
</package>
