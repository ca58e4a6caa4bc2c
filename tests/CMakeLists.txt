find_package(GTest REQUIRED)
include(GoogleTest)

# classmate_test(NAME SOURCES ... DEPS ...): one GoogleTest executable, its
# tests registered with CTest. Tests find the repository's resources and the
# reference data through these definitions.
function(classmate_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  classmate_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}"
    CLASSMATE_SHARED_DIR="${CLASSMATE_SHARED_DIR}"
    CLASSMATE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(net)
add_subdirectory(io)
add_subdirectory(slam)
add_subdirectory(rgbd)
add_subdirectory(localization)
add_subdirectory(eval)
add_subdirectory(nav)
add_subdirectory(cloud)
add_subdirectory(perception)
add_subdirectory(experiment)
if(CLASSMATE_BUILD_GUI)
  add_subdirectory(gui)
endif()
