cmake_minimum_required(VERSION 3.0.2)
project(integration_tests)

set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS explore_msgs geometry_msgs nav_msgs roscpp rosgraph_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_fixture
  CATKIN_DEPENDS explore_msgs geometry_msgs nav_msgs roscpp rosgraph_msgs
)
include_directories(include ${catkin_INCLUDE_DIRS})

# Toolchain fixture: ROS-free logic in a library, a thin node around it.
add_library(${PROJECT_NAME}_fixture src/unknown_centroid.cpp)
add_executable(toolchain_goal_server nodes/toolchain_goal_server.cpp)
add_dependencies(toolchain_goal_server ${catkin_EXPORTED_TARGETS})
target_link_libraries(toolchain_goal_server ${PROJECT_NAME}_fixture ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_fixture toolchain_goal_server
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_install_python(PROGRAMS rostest/toolchain_client_test.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

  catkin_add_gtest(test_unknown_centroid gtest/test_unknown_centroid.cpp)
  target_link_libraries(test_unknown_centroid ${PROJECT_NAME}_fixture)

  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/pytest --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

  add_rostest(rostest/toolchain.test DEPENDENCIES toolchain_goal_server)

  # The fault suite: nodes of real episodes SIGKILLed (fault_suite/; alone: scripts/run_fault_suite.sh).
  catkin_run_tests_target("pytest" fault_suite "pytest-fault_suite.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/fault_suite --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-fault_suite.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
