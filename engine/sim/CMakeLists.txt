# The simulated classroom robot: base, odometry, LiDAR, RGB-D camera, children,
# ground truth; its output as a session (the format is engine/io's).
# Plain C++ (no Qt, no VTK, no sockets).
classmate_library(classmate_sim
  SOURCES
    random.cc
    diff_drive.cc
    odometry_model.cc
    clearance_map.cc
    solid_distance.cc
    plane_caster.cc
    lidar.cc
    mesh.cc
    rasterizer.cc
    texture.cc
    rgbd_camera.cc
    children.cc
    route_driver.cc
    simulator.cc
    session_recording.cc
  PUBLIC_DEPS classmate_world classmate_io classmate_common Eigen3::Eigen)
# The simulator must be fast even in Debug-ish builds of the rest.
target_compile_options(classmate_sim PRIVATE -O2)
