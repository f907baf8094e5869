# simulator component: targets, install rules and tests (owned by the simulator work).

# ROS-free library: Stage world parsing, bitmaps, ground-truth grid, ray casting,
# robot, odometry and laser models, reachable area, the simulation loop and its stepper (pacing, pauses,
# the lockstep handshake on ${PROJECT_NAME}_lockstep's barrier), and what the node used to
# work out itself: the world's simulation settings, the start pose text, the served ground truth.
add_library(${PROJECT_NAME}_world
  src/world/bitmap_image.cpp
  src/world/diff_drive_robot.cpp
  src/world/disc_collision.cpp
  src/world/distance_transform.cpp
  src/world/ground_truth_raster.cpp
  src/world/laser_model.cpp
  src/world/laser_selection.cpp
  src/world/map_server_loader.cpp
  src/world/odometry_model.cpp
  src/world/pose_text.cpp
  src/world/reachable_area.cpp
  src/world/real_time_pacer.cpp
  src/world/simulation.cpp
  src/world/simulation_stepper.cpp
  src/world/stage_world_loader.cpp
  src/world/world_loader.cpp
  src/world/world_rasterizer.cpp
  src/world/world_simulation_config.cpp
  src/world/worldfile_parser.cpp
  src/world/worldfile_tokenizer.cpp)
target_link_libraries(${PROJECT_NAME}_world ${PROJECT_NAME}_geometry ${PROJECT_NAME}_lockstep ${YAML_CPP_LIBRARIES})

# The node: a thin adapter between ROS messages and the library.
add_executable(simulator nodes/simulator_node.cpp nodes/simulator_params.cpp)
add_dependencies(simulator ${catkin_EXPORTED_TARGETS})
target_link_libraries(simulator ${PROJECT_NAME}_world ${PROJECT_NAME}_lockstep ${PROJECT_NAME}_slam_evaluation
  ${catkin_LIBRARIES})

catkin_install_python(PROGRAMS scripts/benchmark_simulator test/simulator_test_node.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS simulator ${PROJECT_NAME}_world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/world DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/${PROJECT_NAME})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_world
    test/world/test_bad_input_catalogue.cpp
    test/world/test_bitmap_scaling.cpp
    test/world/test_collision.cpp
    test/world/test_ground_truth_raster.cpp
    test/world/test_laser_selection.cpp
    test/world/test_main.cpp
    test/world/test_map_server_loader.cpp
    test/world/test_pose_text.cpp
    test/world/test_ray_casting.cpp
    test/world/test_reachable_area.cpp
    test/world/test_real_time_pacer.cpp
    test/world/test_sensor_schedule.cpp
    test/world/test_simulation.cpp
    test/world/test_simulation_stepper.cpp
    test/world/test_stage_features.cpp
    test/world/test_stage_simple_world.cpp
    test/world/test_stage_world_loader.cpp
    test/world/test_world_simulation_config.cpp
    test/world/test_worldfile_parser.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test/world)
  target_compile_definitions(test_world PRIVATE FIXTURE_DIR="${PROJECT_SOURCE_DIR}/test/world/fixtures")
  target_link_libraries(test_world ${PROJECT_NAME}_world)
  add_rostest(test/simulator.test DEPENDENCIES simulator)
endif()
