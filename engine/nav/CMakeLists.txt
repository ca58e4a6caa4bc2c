# Navigation: the costmap, global planners, and (coming) the local controller
# and the navigator's behaviour. Plain C++: no Qt, no sockets.
classmate_library(classmate_nav
  SOURCES
    global_planner.cc
    astar_planner.cc
    segment_check.cc
    random_tree.cc
    random_walk.cc
    chain_seeds.cc
    chain_evolution.cc
    genetic_planner.cc
    movingai_costmap.cc
  PUBLIC_DEPS classmate_io classmate_common Eigen3::Eigen)
