find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
classmate_library(classmate_slam
  SOURCES
    probability_grid.cc
    submap.cc
    scan_matcher.cc
    localizability.cc
    fast_correlative_matcher.cc
    odometry_model.cc
    pose_graph.cc
    consistency_check.cc
    occupancy_map.cc
    hit_density_grid.cc
    local_slam.cc
    sensor_pipeline.cc
    scan_descriptor.cc
    loop_closure.cc
    global_slam.cc
    scan_trajectory.cc
    visual_worker.cc
    slam_2d.cc
    map_compositor.cc
    slam_snapshot.cc
    online_slam.cc
    likelihood_field.cc
    map_localizer.cc
    map_files.cc
    submap_trimmer.cc
    slam_config.cc
  PUBLIC_DEPS classmate_common Eigen3::Eigen Threads::Threads
  # classmate_io: map files (native and map_server), plain formats with no SLAM knowledge;
  # classmate_rgbd: the camera keyframes OnlineSlam registers (visual_worker.cc)
  PRIVATE_DEPS classmate_io classmate_rgbd Ceres::ceres opencv_core opencv_imgproc)
target_include_directories(classmate_slam SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
