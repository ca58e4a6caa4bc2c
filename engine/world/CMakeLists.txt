classmate_library(classmate_world
  SOURCES
    world.cc
    world_loader.cc
    floor_plan.cc
    room_generator.cc
  PUBLIC_DEPS classmate_common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
