find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
classmate_test(rgbd_test
  SOURCES
    rgbd_odometry_test.cc
    rgbd_dataset_test.cc
    eval_rgbd_cli_test.cc
    mount_calibration_test.cc
    voxel_cloud_test.cc
    visual_links_test.cc
  DEPS classmate_rgbd classmate_slam classmate_io classmate_sim classmate_world opencv_core opencv_imgcodecs)
target_include_directories(rgbd_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# eval_rgbd_cli_test runs the classmate executable.
add_dependencies(rgbd_test classmate)
