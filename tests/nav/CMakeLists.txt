classmate_test(nav_test
  SOURCES
    astar_planner_test.cc
    movingai_benchmark_test.cc
    layered_costmap_test.cc
    inflation_test.cc
    depth_obstacle_layer_test.cc
    zones_test.cc
    navigator_test.cc
    obstacle_tracker_test.cc
    recognised_obstacles_test.cc
    nav_runtime_test.cc
    segment_check_test.cc
    random_seeds_test.cc
    genetic_planner_test.cc
    plan_cli_test.cc
  DEPS classmate_nav classmate_io)
# plan_cli_test runs the classmate executable.
add_dependencies(nav_test classmate)
