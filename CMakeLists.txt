# Top-level CMakeLists.txt of the catkin workspace: the repository root is the
# source space. Delegate to catkin's own toplevel file (what catkin_init_workspace
# links), which finds every package.xml below this folder.
cmake_minimum_required(VERSION 3.0.2)
include(/usr/share/catkin/cmake/toplevel.cmake)
