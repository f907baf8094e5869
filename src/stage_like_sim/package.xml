<?xml version="1.0"?>
<package format="2">
  <name>stage_like_sim</name>
  <version>0.1.0</version>
  <description>
    Lightweight stand-ins for Stage, gmapping and move_base: a grid simulator that loads Stage worlds,
    a scan-matching grid SLAM and an A* planner behind the move_base action, on the standard topics and frames.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>explore_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libfcl-dev</depend>
  <build_depend>libstb-dev</build_depend>
  <build_depend>rosbag</build_depend>
  <build_depend>tf2_msgs</build_depend>
  <!-- scripts/benchmark_simulator and the simulator rostest node -->
  <exec_depend>grid_tours</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
