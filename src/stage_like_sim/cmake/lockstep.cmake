# Lockstep (doc/interfaces.md; README "Lockstep"): the ROS-free handshake library ${PROJECT_NAME}_lockstep
# (the simulator's barrier and watchdog, the consumers' step schedule) and its gtests. The ROS side
# is in the nodes (simulator_node.cpp over the world library's SimulationStepper; nodes/lockstep_consumer.h
# for grid_slam and the planner).

add_library(${PROJECT_NAME}_lockstep src/lockstep/lockstep_barrier.cpp)

install(TARGETS ${PROJECT_NAME}_lockstep
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/lockstep DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_lockstep test/lockstep/test_lockstep_barrier.cpp)
  if(TARGET test_lockstep)
    target_link_libraries(test_lockstep ${PROJECT_NAME}_lockstep ${GTEST_MAIN_LIBRARIES})
  endif()
endif()
