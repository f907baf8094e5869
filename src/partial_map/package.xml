<?xml version="1.0"?>
<package format="2">
  <name>partial_map</name>
  <version>0.1.0</version>
  <description>
    Frontier exploration with and without the predicted layout (thesis §4.2, §5.3): frontier detection,
    candidate locations, multi-criteria utility, strategies, early stop, the navigator and its metrics.
    The experiment runner of thesis chapter 6 is the package exploration_experiments (its commands keep
    aliases here).
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>explore_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <exec_depend>exploration_experiments</exec_depend>
  <test_depend>map_analyzer</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
