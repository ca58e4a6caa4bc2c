find_package(ZLIB REQUIRED)
classmate_test(io_test
  SOURCES
    carmen_reader_test.cc
    rosbag_reader_test.cc
    relations_test.cc
    shared_data_test.cc
    chunk_file_test.cc
    session_test.cc
    session_log_test.cc
    map_reader_test.cc
    slam_map_file_test.cc
  DEPS classmate_io classmate_sim ZLIB::ZLIB)
