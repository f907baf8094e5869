cmake_minimum_required(VERSION 3.0.2)
project(partial_map)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs roscpp rosgraph_msgs rospy std_msgs std_srvs tf2 tf2_geometry_msgs tf2_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)

# ROS-free exploration library (frontiers, candidates, gains, utility, strategies) + two thin nodes.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_exploration
  CATKIN_DEPENDS actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs roscpp rosgraph_msgs rospy std_msgs std_srvs tf2 tf2_geometry_msgs tf2_msgs tf2_ros visualization_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()

include(cmake/exploration.cmake)  # exploration library + exploration node
include(cmake/navigator.cmake)    # navigator node + metrics

# The experiment harness is the package exploration_experiments; these are its old command names, kept as aliases.
catkin_install_python(PROGRAMS scripts/experiment scripts/report scripts/map_snapshots scripts/tail_breakdown
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
