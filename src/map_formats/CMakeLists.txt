cmake_minimum_required(VERSION 3.0.2)
project(map_formats)

find_package(catkin REQUIRED)

# ROS-free readers (src/map_formats) shared by map_analyzer, world_generator and the experiment harness.
catkin_python_setup()

catkin_package()

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
