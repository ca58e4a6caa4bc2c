classmate_test(slam_test
  SOURCES
    probability_grid_test.cc
    hit_density_grid_test.cc
    scan_matcher_test.cc
    pose_graph_test.cc
    localizability_test.cc
    consistency_check_test.cc
    loop_drift_test.cc
    slam_integration_test.cc
    sensor_collator_test.cc
    sensor_pipeline_test.cc
    map_compositor_test.cc
    online_slam_test.cc
    map_localizer_test.cc
    map_files_test.cc
    submap_trimmer_test.cc
    slam_config_test.cc
    config_file_test.cc
    slam_cli_test.cc
    scan_trajectory_test.cc
  DEPS classmate_slam classmate_io classmate_cli_config)
# slam_cli_test runs the classmate executable.
add_dependencies(slam_test classmate)
