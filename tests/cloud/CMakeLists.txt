classmate_test(cloud_test
  SOURCES
    live_cloud_test.cc
  DEPS classmate_cloud classmate_slam)
