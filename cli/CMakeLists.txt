# `classmate`: the command-line front of the engine (sim, slam, eval, ...).
add_executable(classmate
  main.cc
  world_command.cc
  sim_command.cc
  slam_command.cc
  slam_online.cc
  eval_command.cc)
classmate_target_defaults(classmate)
target_link_libraries(classmate PRIVATE classmate_world)
target_link_libraries(classmate PRIVATE classmate_sim)
target_link_libraries(classmate PRIVATE classmate_slam classmate_io yaml-cpp)
