<?xml version="1.0"?>
<package format="2">
  <name>map_formats</name>
  <version>0.1.0</version>
  <description>
    Readers of the map file formats the Python tools share, one per format: map_server maps (YAML +
    image, with map_server's trinary classification) and the subset of Stage worldfiles the tools need
    (floorplan bitmap and placement, robot pose, laser range). ROS-free.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
