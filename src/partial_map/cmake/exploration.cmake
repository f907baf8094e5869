# exploration component: targets, install rules and tests.

# ROS-free library: frontier detection (Alg. 2), candidates (Alg. 3), path distances, visible-area
# gain, utility, strategies, next-goal selection (Alg. 1), blacklist, the navigator's goal loop
# (§5.3) and the run metrics.
add_library(${PROJECT_NAME}_exploration
  src/candidate_location.cpp
  src/decision_log.cpp
  src/exploration_metrics.cpp
  src/frontier_detection.cpp
  src/frontier_properties.cpp
  src/frontier_rules.cpp
  src/goal_answer.cpp
  src/goal_blacklist.cpp
  src/goal_clearance.cpp
  src/goal_loop.cpp
  src/goal_monitor.cpp
  src/grid_map.cpp
  src/localization_error.cpp
  src/lockstep_view.cpp
  src/next_goal_selection.cpp
  src/on_the_way_pickup.cpp
  src/path_distance.cpp
  src/repeated_goal_detector.cpp
  src/run_arguments.cpp
  src/run_results.cpp
  src/strategies/exploration_strategy.cpp
  src/strategies/layout_early_stop.cpp
  src/strategies/layout_gain_strategy.cpp
  src/strategies/layout_strategy.cpp
  src/strategies/nbv_es_strategy.cpp
  src/strategies/nbv_exp_strategy.cpp
  src/strategies/nbv_strategy.cpp
  src/strategies/nearest_frontier_strategy.cpp
  src/strategies/strategy_factory.cpp
  src/utility.cpp
  src/visible_area_gain.cpp
)
target_compile_options(${PROJECT_NAME}_exploration PRIVATE -Wall -Wextra)
find_package(Threads REQUIRED)
target_link_libraries(${PROJECT_NAME}_exploration Threads::Threads)  # nbv gains scored in parallel

add_executable(exploration_node nodes/exploration_node.cpp nodes/layout_service_client.cpp nodes/ros_conversions.cpp)
set_target_properties(exploration_node PROPERTIES OUTPUT_NAME exploration PREFIX "")
add_dependencies(exploration_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(exploration_node ${PROJECT_NAME}_exploration ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_exploration
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS exploration_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t test_frontier_detection test_candidate_location test_utility test_visible_area_gain
            test_goal_blacklist test_goal_clearance test_path_distance test_strategies test_exploration_metrics
            test_localization_error test_repeated_goal_detector test_lockstep_view
            test_frontier_properties test_frontier_rules test_goal_loop test_goal_answer test_run_arguments
            test_layout_gain_strategies test_on_the_way_pickup)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} ${PROJECT_NAME}_exploration gtest_main)
  endforeach()
  # The nodes' message conversions (no master needed).
  catkin_add_gtest(test_ros_conversions nodes/test_ros_conversions.cpp nodes/ros_conversions.cpp)
  target_link_libraries(test_ros_conversions ${PROJECT_NAME}_exploration ${catkin_LIBRARIES} gtest_main)
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_install_python(PROGRAMS test/rostest/exploration_node_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/rostest/exploration_node.test DEPENDENCIES exploration_node)
endif()
