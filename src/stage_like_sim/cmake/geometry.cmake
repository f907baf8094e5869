# Shared geometry: the ROS-free library ${PROJECT_NAME}_geometry that the world, slam and planning
# libraries all build on (planar poses and angles, grid geometry and world <-> cell conversion, cell indices, exact
# grid traversal, least-squares rigid fits), and its gtests. Included from the package
# CMakeLists.txt before the component files.

add_library(${PROJECT_NAME}_geometry
  src/geometry/grid_traversal.cpp
  src/geometry/pose2d.cpp
  src/geometry/rigid_fit.cpp)

install(TARGETS ${PROJECT_NAME}_geometry
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_geometry
    test/geometry/test_grid_traversal.cpp
    test/geometry/test_pose2d.cpp
    test/geometry/test_rigid_fit.cpp)
  if(TARGET test_geometry)
    target_link_libraries(test_geometry ${PROJECT_NAME}_geometry ${GTEST_MAIN_LIBRARIES})
  endif()
endif()
