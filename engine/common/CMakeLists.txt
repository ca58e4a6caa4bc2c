classmate_library(classmate_common
  SOURCES
    rigid2.cc
    thread_util.cc
    nearest_name.cc
  PUBLIC_DEPS Eigen3::Eigen)
