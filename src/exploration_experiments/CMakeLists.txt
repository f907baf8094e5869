# experiment component: the Python experiment runner (module src/partial_map/, scripts experiment and report),
# installed through catkin_python_setup() in the package CMakeLists, and its pytest suite.
# test/experiment/fake_navigator: a rospy node for the runner test with the real roslaunch.
catkin_install_python(PROGRAMS scripts/experiment scripts/report scripts/map_snapshots scripts/tail_breakdown
  test/experiment/fake_navigator
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" experiment "pytest-experiment.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test/experiment --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-experiment.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
