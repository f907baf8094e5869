# grid_slam component: targets, install rules and tests (owned by the grid_slam work).
# ROS-free mapping + scan matching library ${PROJECT_NAME}_slam, the thin grid_slam node,
# the evaluation script, gtests and a rostest with the simulator.

add_library(${PROJECT_NAME}_slam
  src/slam/beam_update.cpp
  src/slam/correlative_scan_matcher.cpp
  src/slam/grid_slam.cpp
  src/slam/laser_scan.cpp
  src/slam/likelihood_field.cpp
  src/slam/log_odds_grid.cpp
  src/slam/loop_closure.cpp
  src/slam/loop_detector.cpp
  src/slam/map_renderer.cpp
  src/slam/motion_gate.cpp
  src/slam/observed_endpoints.cpp
  src/slam/occupancy_export.cpp
  src/slam/pose_graph.cpp
  src/slam/pose_graph_compaction.cpp
  src/slam/wall_surfels.cpp)

find_package(Threads REQUIRED)
target_link_libraries(${PROJECT_NAME}_slam ${PROJECT_NAME}_geometry Threads::Threads)

add_executable(grid_slam nodes/grid_slam_node.cpp nodes/grid_slam_params.cpp)
add_dependencies(grid_slam ${catkin_EXPORTED_TARGETS})
target_link_libraries(grid_slam ${PROJECT_NAME}_slam ${PROJECT_NAME}_lockstep ${catkin_LIBRARIES})

# grid_slam offline over a recorded bag, measured against its ground truth (doc/grid_slam.md).
add_executable(slam_replay nodes/grid_slam_params.cpp nodes/slam_replay_node.cpp)
add_dependencies(slam_replay ${catkin_EXPORTED_TARGETS})
target_link_libraries(slam_replay ${PROJECT_NAME}_slam_evaluation ${PROJECT_NAME}_slam ${PROJECT_NAME}_world ${catkin_LIBRARIES})

# Heading drift along synthetic corridors (doc/grid_slam.md): rosrun stage_like_sim corridor_drift
add_executable(corridor_drift scripts/corridor_drift.cpp test/slam/synthetic_world.cpp)
target_include_directories(corridor_drift PRIVATE test/slam)
target_link_libraries(corridor_drift ${PROJECT_NAME}_slam)

install(TARGETS ${PROJECT_NAME}_slam
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS corridor_drift grid_slam slam_replay RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS scripts/evaluate_slam test/slam/grid_slam_rostest.py test/slam/slam_replay_rostest.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_slam_library
    test/slam/synthetic_world.cpp
    test/slam/test_beam_update.cpp
    test/slam/test_grid_slam.cpp
    test/slam/test_log_odds_grid.cpp
    test/slam/test_loop_closure.cpp
    test/slam/test_main.cpp
    test/slam/test_observed_endpoints.cpp
    test/slam/test_pose_graph.cpp
    test/slam/test_pose_graph_compaction.cpp
    test/slam/test_scan_matcher.cpp
    test/slam/test_wall_surfels.cpp)
  if(TARGET test_slam_library)
    target_link_libraries(test_slam_library ${PROJECT_NAME}_slam)
  endif()
  add_rostest(test/grid_slam.test DEPENDENCIES grid_slam simulator)
  add_rostest(test/slam_replay.test DEPENDENCIES grid_slam simulator slam_replay)
endif()
