# engine/rgbd: depth -> points, RGB-D odometry (seed 001's pairwise 6D
# transforms), camera-LiDAR calibration (seed 001's eq. 2). OpenCV and Ceres
# inside; no Qt, VTK or sockets.
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
find_package(Ceres REQUIRED)
classmate_library(classmate_rgbd
  SOURCES
    prepared_frame.cc
    sparse_alignment.cc
    dense_icp.cc
    rgbd_odometry.cc
    mount_calibration.cc
    voxel_cloud.cc
    visual_links.cc
  PUBLIC_DEPS classmate_common Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_features2d Ceres::ceres)
target_include_directories(classmate_rgbd SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
