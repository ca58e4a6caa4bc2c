# engine/localization: seed 000's localizer — a particle filter on a saved
# map with the odometry arc motion model, the four-part laser model U, the
# visual model V and their fused product; an AMCL-equivalent likelihood-field
# model beside it. OpenCV (ORB) inside; no Qt, VTK or sockets.
find_package(OpenCV REQUIRED COMPONENTS core features2d)
find_package(Threads REQUIRED)
classmate_library(classmate_localization
  SOURCES
    motion_model.cc
    range_field.cc
    beam_model.cc
    beam_em.cc
    mcl.cc
    visual_landmarks.cc
    landmark_keyframes.cc
    visual_model.cc
    particle_filter.cc
    global_seed.cc
    particle_localizer.cc
  PUBLIC_DEPS classmate_common classmate_slam Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS classmate_io opencv_core opencv_features2d)
target_include_directories(classmate_localization SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
