<?xml version="1.0"?>
<package format="2">
  <name>world_generator</name>
  <version>0.1.0</version>
  <description>
    Seeded floor-plan generator of office/school buildings (thesis §6.1.1 environment classes) with
    ground-truth room segmentation, writers for Stage 4 worlds and map_server maps, and importers from
    map_server maps, HouseExpo floor plans and floor-plan images with a ground-truth segmentation. The bundled worlds live in the workspace's worlds/ folder.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <exec_depend>map_formats</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-shapely</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>explore_msgs</test_depend>
  <test_depend>grid_tours</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>stage_like_sim</test_depend>
</package>
