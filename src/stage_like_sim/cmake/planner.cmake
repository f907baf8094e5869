# planner component (move_base stand-in): the ROS-free planning library, the planner node, the A*
# benchmark and the tests. Included from the package CMakeLists.txt.

add_library(${PROJECT_NAME}_planning
  src/planning/astar_planner.cpp
  src/planning/costmap.cpp
  src/planning/costmap_inflation.cpp
  src/planning/disc_footprint_check.cpp
  src/planning/goal_validation.cpp
  src/planning/navigation_executive.cpp
  src/planning/path_follower.cpp
  src/planning/progress_monitor.cpp
  src/planning/rotate_recovery.cpp)
target_link_libraries(${PROJECT_NAME}_planning ${PROJECT_NAME}_geometry)

add_executable(planner nodes/planner_node.cpp)
add_dependencies(planner ${catkin_EXPORTED_TARGETS})
target_link_libraries(planner ${PROJECT_NAME}_planning ${PROJECT_NAME}_lockstep ${catkin_LIBRARIES})

# rosrun stage_like_sim benchmark_planner [--width W --height H --runs N]
add_executable(benchmark_planner scripts/benchmark_planner.cpp)
target_link_libraries(benchmark_planner ${PROJECT_NAME}_planning)

install(TARGETS benchmark_planner planner ${PROJECT_NAME}_planning
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/planning DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest binary per library component; gtest_main provides main().
  function(planning_gtest name source)
    catkin_add_gtest(${name} ${source})
    target_link_libraries(${name} ${PROJECT_NAME}_planning ${GTEST_MAIN_LIBRARIES} ${ARGN})
  endfunction()
  planning_gtest(test_planning_costmap_inflation test/planning/test_costmap_inflation.cpp)
  planning_gtest(test_planning_astar test/planning/test_astar_planner.cpp)
  planning_gtest(test_planning_goal_validation test/planning/test_goal_validation.cpp)
  # libfcl is the independent oracle for the closed-form capsule/cell distances.
  planning_gtest(test_planning_disc_footprint test/planning/test_disc_footprint_check.cpp ${FCL_LIBRARIES})
  planning_gtest(test_planning_path_follower test/planning/test_path_follower.cpp)
  planning_gtest(test_planning_progress_monitor test/planning/test_progress_monitor.cpp)
  planning_gtest(test_planning_navigation_executive test/planning/test_navigation_executive.cpp)
  # The node against a fake /map and tf (no simulator needed).
  add_rostest(test/planning/planner_node.test DEPENDENCIES planner)
  # Simulator + planner on a bundled world, with the ground-truth map and then with grid_slam.
  add_rostest(test/navigation_gt_map.test DEPENDENCIES planner simulator)
  add_rostest(test/navigation.test DEPENDENCIES grid_slam planner simulator)
endif()

catkin_install_python(PROGRAMS test/planning/ground_truth_map_publisher.py test/planning/navigation_test.py
  test/planning/planner_node_test.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
