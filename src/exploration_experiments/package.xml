<?xml version="1.0"?>
<package format="2">
  <name>exploration_experiments</name>
  <version>0.1.0</version>
  <description>
    The experiment harness of thesis chapter 6: runs matrices of exploration episodes of the whole stack
    (worlds x strategies x alpha x seeds, locally or on Dask), and turns their result files into the report:
    matched-coverage comparison, early-stop score, the thesis's tables and figures, and a full-map oracle bound.
  </description>
  <maintainer email="dev@example.com">Exploration team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>map_formats</exec_depend>
  <exec_depend>grid_tours</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>explore_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>loopback_bind</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>partial_map</exec_depend>
  <exec_depend>map_analyzer</exec_depend>
  <exec_depend>stage_like_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
