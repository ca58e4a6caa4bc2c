find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
classmate_library(classmate_io
  SOURCES
    log_data.cc
    carmen_reader.cc
    rosbag_reader.cc
    trajectory_io.cc
    relations.cc
    map_writer.cc
    map_reader.cc
    slam_map_file.cc
    pgm_image.cc
    chunk_file.cc
    session_codec.cc
    session_writer.cc
    session_reader.cc
    session_log.cc
    movingai.cc
  PUBLIC_DEPS classmate_common
  PRIVATE_DEPS ZLIB::ZLIB BZip2::BZip2 yaml-cpp)
