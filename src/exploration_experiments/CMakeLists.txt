cmake_minimum_required(VERSION 3.0.2)
project(exploration_experiments)

# The experiment harness of thesis chapter 6 (README.md): a Python package (src/exploration_experiments/,
# installed through catkin_python_setup), its commands and its pytest suite. No C++.
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# test/fake_navigator: a rospy node standing in for the navigator in the runner test with the real roslaunch.
catkin_install_python(PROGRAMS scripts/experiment scripts/report scripts/map_snapshots scripts/tail_breakdown scripts/decision_table scripts/compare_runs
  scripts/layout_accuracy
  scripts/benchmark_stack.py scripts/soak test/fake_navigator
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
