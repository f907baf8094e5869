cmake_minimum_required(VERSION 3.0.2)
project(stage_like_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  roscpp actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs rosgraph_msgs
  sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
pkg_check_modules(FCL REQUIRED fcl)

# One ROS-free library per component; the three nodes are thin adapters.
set(STAGE_LIKE_SIM_LIBRARIES stage_like_sim_world stage_like_sim_slam stage_like_sim_planning)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${STAGE_LIKE_SIM_LIBRARIES}
  CATKIN_DEPENDS roscpp actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs
    rosgraph_msgs sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros visualization_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS}
  ${FCL_INCLUDE_DIRS} /usr/include/stb)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()

# Each component keeps its targets, install rules and tests in its own file.
include(cmake/simulator.cmake)   # world loading, ray casting, robot, the simulator node
include(cmake/grid_slam.cmake)   # occupancy mapping, scan matching, the grid_slam node
include(cmake/planner.cmake)     # costmap, A*, local controller, the move_base stand-in

install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
