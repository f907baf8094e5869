cmake_minimum_required(VERSION 3.0.2)
project(grid_tours)

find_package(catkin REQUIRED)

# ROS-free shortest paths and tours on a ground-truth grid (src/grid_tours), shared by the harness's oracle
# and stage_like_sim's evaluate_slam.
catkin_python_setup()

catkin_package()

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
