find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
classmate_library(classmate_slam
  SOURCES
    probability_grid.cc
    submap.cc
    scan_matcher.cc
    fast_correlative_matcher.cc
    odometry_model.cc
    pose_graph.cc
    occupancy_map.cc
    hit_density_grid.cc
    slam_2d.cc
    slam_config.cc
  PUBLIC_DEPS classmate_common Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres opencv_core opencv_imgproc)
target_include_directories(classmate_slam SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
