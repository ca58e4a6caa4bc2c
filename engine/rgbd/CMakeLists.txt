# engine/rgbd: depth -> points, RGB-D odometry (seed 001's pairwise 6D
# transforms). OpenCV (features2d) inside; no Qt, VTK or sockets.
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
classmate_library(classmate_rgbd
  SOURCES
    prepared_frame.cc
    sparse_alignment.cc
    dense_icp.cc
    rgbd_odometry.cc
  PUBLIC_DEPS classmate_common Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_features2d)
target_include_directories(classmate_rgbd SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
