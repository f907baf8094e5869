cmake_minimum_required(VERSION 3.0.2)
project(loopback_bind)

# An LD_PRELOAD library, not one to link against (README.md): nothing is exported.
find_package(catkin REQUIRED)
catkin_package()

add_library(${PROJECT_NAME} SHARED src/loopback_bind.c)
target_link_libraries(${PROJECT_NAME} ${CMAKE_DL_LIBS})

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_run_tests_target("pytest" ${PROJECT_NAME} "pytest-${PROJECT_NAME}.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${PROJECT_NAME}.xml"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDENCIES ${PROJECT_NAME})
endif()
