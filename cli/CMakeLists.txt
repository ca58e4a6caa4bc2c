# `classmate`: the command-line front of the engine (sim, slam, eval, ...).
add_executable(classmate
  main.cc
  world_command.cc
  sim_command.cc
  slam_command.cc
  eval_command.cc
  eval_relations.cc
  eval_ate.cc
  eval_map.cc)
classmate_target_defaults(classmate)
target_link_libraries(classmate PRIVATE classmate_world)
target_link_libraries(classmate PRIVATE classmate_sim)
target_link_libraries(classmate PRIVATE classmate_slam classmate_io classmate_eval yaml-cpp)
