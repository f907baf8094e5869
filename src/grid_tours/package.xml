<?xml version="1.0"?>
<package format="2">
  <name>grid_tours</name>
  <version>0.1.0</version>
  <description>
    Ground-truth grids and the shortest paths and tours on them, shared by the experiment harness (oracle
    bound, reports) and stage_like_sim's SLAM evaluation drive: a world's free grid read from a Stage world
    or map_server map (through map_formats) or from the simulator's served grid; the reachable cells of a
    robot-inflated grid as a weighted
    8-connected graph (Dijkstra through scipy.sparse.csgraph) and short open tours through waypoints
    (nearest neighbour, then 2-opt). ROS-free.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <exec_depend>map_formats</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
