cmake_minimum_required(VERSION 3.0.2)
project(world_generator)

find_package(catkin REQUIRED)

catkin_python_setup()

# Pure Python package: the module under src/world_generator/ and four command-line scripts.
catkin_package()

catkin_install_python(PROGRAMS
  scripts/generate
  scripts/import_map
  scripts/import_houseexpo
  scripts/import_floorplan
  test/simulator_loads_worlds.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every bundled world in the simulator of stage_like_sim (needs its simulator target built).
  add_rostest(test/simulator_loads_worlds.test)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
