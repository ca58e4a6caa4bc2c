classmate_test(slam_test
  SOURCES
    probability_grid_test.cc
    hit_density_grid_test.cc
    scan_matcher_test.cc
    pose_graph_test.cc
    slam_integration_test.cc
    slam_config_test.cc
  DEPS classmate_slam classmate_io)
