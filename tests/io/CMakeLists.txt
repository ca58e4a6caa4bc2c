find_package(ZLIB REQUIRED)
classmate_test(io_test
  SOURCES
    carmen_reader_test.cc
    rosbag_reader_test.cc
    relations_test.cc
    shared_data_test.cc
  DEPS classmate_io ZLIB::ZLIB)
