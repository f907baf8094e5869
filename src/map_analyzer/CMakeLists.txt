cmake_minimum_required(VERSION 3.0.2)
project(map_analyzer)

find_package(catkin REQUIRED COMPONENTS explore_msgs geometry_msgs nav_msgs rospy std_msgs visualization_msgs)

# ROS-free pipeline of thesis §4.3 (src/map_analyzer), installed for rospy nodes and scripts.
catkin_python_setup()

catkin_package(CATKIN_DEPENDS explore_msgs geometry_msgs nav_msgs rospy std_msgs visualization_msgs)

catkin_install_python(PROGRAMS
  nodes/layout_service
  scripts/layout
  scripts/evaluate_layout
  scripts/benchmark_latency
  test/service_client_test
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_rostest(test/layout_service.test)
endif()
