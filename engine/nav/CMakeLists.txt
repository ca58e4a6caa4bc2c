# Navigation: the layered costmap, zones, global planners, and (coming) the
# local controller and the navigator's behaviour. Plain C++: no Qt, no
# sockets; OpenCV for the inflation's distance transform, yaml-cpp for the
# zones file.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
classmate_library(classmate_nav
  SOURCES
    polygon.cc
    footprint.cc
    zones.cc
    map_sidecar.cc
    depth_obstacle_layer.cc
    inflation.cc
    layered_costmap.cc
    filter_masks.cc
    global_planner.cc
    astar_planner.cc
    segment_check.cc
    random_tree.cc
    random_walk.cc
    chain_seeds.cc
    chain_evolution.cc
    genetic_planner.cc
    movingai_costmap.cc
    obstacle_tracker.cc
    recognised_obstacles.cc
    dwa_controller.cc
    path_smoother.cc
    navigator.cc
    nav_runtime.cc
  PUBLIC_DEPS classmate_io classmate_common Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS opencv_core opencv_imgproc yaml-cpp)
target_include_directories(classmate_nav SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
