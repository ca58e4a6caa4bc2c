# engine/cloud: the live 3D map — RGB-D keyframes hung on the SLAM graph's
# nodes, composed into one voxel-filtered coloured cloud that follows the
# optimised graph, on its own thread beside the SLAM runtime. No Qt, VTK or
# sockets.
find_package(Threads REQUIRED)
classmate_library(classmate_cloud
  SOURCES
    live_cloud.cc
    cloud_mapper.cc
  PUBLIC_DEPS classmate_common classmate_localization classmate_rgbd classmate_slam Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS classmate_nav)
