<?xml version="1.0"?>
<package format="2">
  <name>integration_tests</name>
  <version>0.1.0</version>
  <description>
    Cross-package integration tests of the workspace (rostest), the toolchain check (C++ and Python nodes
    exchanging an explore_msgs service under simulated time), the fault suite (nodes of real episodes
    killed) and the workspace lint.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>explore_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-opencv</test_depend>
  <test_depend>partial_map</test_depend>
  <test_depend>exploration_experiments</test_depend>
  <test_depend>stage_like_sim</test_depend>
  <test_depend>map_analyzer</test_depend>
  <test_depend>world_generator</test_depend>
</package>
