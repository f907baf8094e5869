<?xml version="1.0"?>
<package format="2">
  <name>explore_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services shared by the predictive-layout exploration nodes.</description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
