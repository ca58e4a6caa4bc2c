cmake_minimum_required(VERSION 3.22)
# Debian's VTK 9.1 config pulls in VTK::mpi, whose link interface needs MPI::MPI_C:
# the C language must be enabled (see ../shared/notes/platform.md).
project(Classmate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(CLASSMATE_BUILD_GUI "Build the Qt/VTK console" ON)
option(CLASSMATE_BUILD_TESTS "Build the tests" ON)
option(CLASSMATE_WERROR "Treat warnings in our own code as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ClassmateTarget)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

set(CLASSMATE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Reference data folder (../shared beside the checkout)")
set(CLASSMATE_RESOURCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(engine)
add_subdirectory(net)
add_subdirectory(cli)
if(CLASSMATE_BUILD_GUI)
  add_subdirectory(gui)
endif()
if(CLASSMATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
