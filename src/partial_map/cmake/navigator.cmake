# navigator component: targets, install rules and tests.

# The ROS side of the exploration library's goal loop (goal_loop.h, thesis §5.3) and its measurements.
add_executable(navigator_node nodes/goal_request_client.cpp nodes/lockstep_consumer.cpp nodes/navigator_messages.cpp
  nodes/navigator_node.cpp nodes/navigator_params.cpp nodes/navigator_prerequisites.cpp nodes/planner_client.cpp
  nodes/robot_pose_source.cpp nodes/ros_conversions.cpp nodes/run_measurements.cpp nodes/simulator_clock.cpp)
set_target_properties(navigator_node PROPERTIES OUTPUT_NAME navigator PREFIX "")
add_dependencies(navigator_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(navigator_node ${PROJECT_NAME}_exploration ${catkin_LIBRARIES})
install(TARGETS navigator_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_install_python(PROGRAMS test/rostest/navigator_node_check.py test/rostest/navigator_frontier_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  add_rostest(test/rostest/navigator_node.test DEPENDENCIES navigator_node)
  add_rostest(test/rostest/navigator_frontier_check.test DEPENDENCIES navigator_node)
  add_rostest(test/rostest/navigator_frontier_check.test ARGS precompute:=true DEPENDENCIES navigator_node)
endif()

# End-to-end rostests of the whole stack on the bundled `small` world (need stage_like_sim and map_analyzer).
if(CATKIN_ENABLE_TESTING)
  catkin_install_python(PROGRAMS test/rostest/e2e_check.py test/rostest/e2e_wall_goal_check.py test/rostest/e2e_controls_check.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  foreach(t e2e_layout_es e2e_nbv e2e_nbv_es e2e_analyzer_killed e2e_wall_goal e2e_controls)
    add_rostest(test/rostest/${t}.test DEPENDENCIES exploration_node navigator_node)
  endforeach()
endif()
