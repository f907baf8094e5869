# SLAM evaluation against ground truth (doc/grid_slam.md, "Offline replay"): the ROS-free library
# ${PROJECT_NAME}_slam_evaluation (ground-truth interpolation, pose errors, map alignment with the true
# walls, trajectory fits, the report and output files of slam_replay) and its gtests. The node that
# reads a bag and calls it is in grid_slam.cmake.

add_library(${PROJECT_NAME}_slam_evaluation
  src/slam_evaluation/map_alignment.cpp
  src/slam_evaluation/output_files.cpp
  src/slam_evaluation/pose_error_stats.cpp
  src/slam_evaluation/replay_report.cpp
  src/slam_evaluation/trajectory_fits.cpp
  src/slam_evaluation/truth_track.cpp)
target_link_libraries(${PROJECT_NAME}_slam_evaluation ${PROJECT_NAME}_world ${PROJECT_NAME}_slam ${PROJECT_NAME}_geometry)

install(TARGETS ${PROJECT_NAME}_slam_evaluation
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_slam_evaluation
    test/slam_evaluation/test_map_alignment.cpp
    test/slam_evaluation/test_output_files.cpp
    test/slam_evaluation/test_pose_error_stats.cpp
    test/slam_evaluation/test_replay_report.cpp
    test/slam_evaluation/test_truth_track.cpp)
  if(TARGET test_slam_evaluation)
    target_link_libraries(test_slam_evaluation ${PROJECT_NAME}_slam_evaluation ${GTEST_MAIN_LIBRARIES})
  endif()
endif()
