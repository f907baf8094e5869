cmake_minimum_required(VERSION 3.0.2)
project(stage_like_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs rosbag roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
pkg_check_modules(FCL REQUIRED fcl)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

# One ROS-free library per component, all on a shared geometry library; the nodes are thin adapters.
set(STAGE_LIKE_SIM_LIBRARIES ${PROJECT_NAME}_geometry ${PROJECT_NAME}_world ${PROJECT_NAME}_slam ${PROJECT_NAME}_planning
  ${PROJECT_NAME}_lockstep ${PROJECT_NAME}_slam_evaluation)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${STAGE_LIKE_SIM_LIBRARIES}
  CATKIN_DEPENDS actionlib actionlib_msgs explore_msgs geometry_msgs move_base_msgs nav_msgs roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros visualization_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS}
  ${FCL_INCLUDE_DIRS} ${STB_INCLUDE_DIR})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()

# Each component keeps its targets, install rules and tests in its own file.
include(cmake/geometry.cmake)    # poses, angles, grid geometry, grid traversal shared by the three components
include(cmake/lockstep.cmake)    # the lockstep handshake (sync:=true): barrier, watchdog, step schedule
include(cmake/simulator.cmake)   # world loading, ray casting, robot, the simulator node
include(cmake/grid_slam.cmake)   # occupancy mapping, scan matching, the grid_slam node, slam_replay
include(cmake/slam_evaluation.cmake)  # SLAM against ground truth: pose errors, map alignment, fits, report files
include(cmake/planner.cmake)     # costmap, A*, local controller, the move_base stand-in

if(CATKIN_ENABLE_TESTING)
  # The conversions every node uses (nodes/ros_conversions.h), tested without a master.
  catkin_add_gtest(test_${PROJECT_NAME}_ros_conversions nodes/test_ros_conversions.cpp)
  if(TARGET test_${PROJECT_NAME}_ros_conversions)
    target_link_libraries(test_${PROJECT_NAME}_ros_conversions ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  endif()
endif()

install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
