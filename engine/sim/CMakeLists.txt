# The simulated classroom robot: base, odometry, LiDAR, RGB-D camera, children,
# ground truth, and session files. Plain C++ (no Qt, no VTK, no sockets).
find_package(ZLIB REQUIRED)
classmate_library(classmate_sim
  SOURCES
    random.cc
    diff_drive.cc
    odometry_model.cc
    clearance_map.cc
    plane_caster.cc
    lidar.cc
    mesh.cc
    rasterizer.cc
    texture.cc
    rgbd_camera.cc
    children.cc
    route_driver.cc
    simulator.cc
    session_codec.cc
    session_writer.cc
    session_reader.cc
  PUBLIC_DEPS classmate_world classmate_common Eigen3::Eigen
  PRIVATE_DEPS ZLIB::ZLIB)
# The simulator must be fast even in Debug-ish builds of the rest.
target_compile_options(classmate_sim PRIVATE -O2)
