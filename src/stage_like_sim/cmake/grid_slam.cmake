# grid_slam component: targets, install rules and tests (owned by the grid_slam work).
# ROS-free mapping + scan matching library, the thin grid_slam node, gtests, a rostest.

add_library(stage_like_sim_slam
  src/slam/pose2d.cpp
  src/slam/laser_scan.cpp
  src/slam/log_odds_grid.cpp
  src/slam/grid_ray_traversal.cpp
  src/slam/beam_update.cpp
  src/slam/wall_surfels.cpp
  src/slam/likelihood_field.cpp
  src/slam/correlative_scan_matcher.cpp
  src/slam/motion_gate.cpp
  src/slam/occupancy_export.cpp
  src/slam/grid_slam.cpp)

add_executable(grid_slam nodes/grid_slam_node.cpp)
add_dependencies(grid_slam ${catkin_EXPORTED_TARGETS})
target_link_libraries(grid_slam stage_like_sim_slam ${catkin_LIBRARIES})

install(TARGETS stage_like_sim_slam
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS grid_slam RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/stage_like_sim/slam DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/stage_like_sim)


if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_slam_library
    test/slam/test_pose2d.cpp
    test/slam/test_grid_ray_traversal.cpp
    test/slam/test_log_odds_grid.cpp
    test/slam/test_beam_update.cpp
    test/slam/test_scan_matcher.cpp
    test/slam/test_grid_slam.cpp
    test/slam/synthetic_world.cpp
    test/slam/test_main.cpp)
  if(TARGET test_slam_library)
    target_link_libraries(test_slam_library stage_like_sim_slam)
  endif()
endif()
