<?xml version="1.0"?>
<package format="2">
  <name>map_analyzer</name>
  <version>0.1.0</version>
  <description>
    Layout reconstruction and prediction of partially observed rooms from an occupancy grid
    (thesis §4.3, §4.4): Canny + Hough walls, MeanShift / spatial clustering, faces, DBSCAN rooms,
    partial rooms from frontiers, geometric prediction, areas and early stop. A ROS service,
    rviz markers and an offline command-line tool.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <depend>rospy</depend>
  <depend>explore_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>map_formats</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>python3-threadpoolctl</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- shapely 2 comes from the workspace venv (setup/requirements.txt); Debian 12 ships 1.8. -->
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
