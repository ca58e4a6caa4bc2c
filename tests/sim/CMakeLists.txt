find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
classmate_test(sim_test
  SOURCES
    lidar_test.cc
    rgbd_camera_test.cc
    odometry_test.cc
    children_test.cc
    worlds_test.cc
    simulator_test.cc
    sim_cli_test.cc
  DEPS classmate_sim ${OpenCV_LIBS})
target_include_directories(sim_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# sim_cli_test runs the classmate executable.
add_dependencies(sim_test classmate)
