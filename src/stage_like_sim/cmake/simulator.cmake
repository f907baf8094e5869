# simulator component: targets, install rules and tests (owned by the simulator work).

# ROS-free library: Stage world parsing, bitmaps, ground-truth grid, ray casting,
# robot, odometry and laser models, reachable area, the simulation loop.
add_library(stage_like_sim_world
  src/world/worldfile_tokenizer.cpp
  src/world/worldfile_parser.cpp
  src/world/stage_world_loader.cpp
  src/world/map_server_loader.cpp
  src/world/bitmap_image.cpp
  src/world/world_rasterizer.cpp
  src/world/world_loader.cpp
  src/world/distance_transform.cpp
  src/world/disc_collision.cpp
  src/world/diff_drive_robot.cpp
  src/world/odometry_model.cpp
  src/world/laser_model.cpp
  src/world/reachable_area.cpp
  src/world/simulation.cpp)
target_link_libraries(stage_like_sim_world ${YAML_CPP_LIBRARIES})

add_executable(simulator nodes/simulator_node.cpp)
add_dependencies(simulator ${catkin_EXPORTED_TARGETS})
target_link_libraries(simulator stage_like_sim_world ${catkin_LIBRARIES})

install(TARGETS stage_like_sim_world simulator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/stage_like_sim/world DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}/stage_like_sim)

