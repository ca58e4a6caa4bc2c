# `classmate`: the command-line front of the engine (sim, slam, eval, ...).
# The --config file format is a library of its own so that tests read it too.
classmate_library(classmate_cli_config
  SOURCES config_file.cc
  PUBLIC_DEPS classmate_slam
  PRIVATE_DEPS yaml-cpp)

add_executable(classmate
  main.cc
  world_command.cc
  sim_command.cc
  slam_command.cc
  slam_online.cc
  slam_config_command.cc
  eval_command.cc
  eval_relations.cc
  eval_ate.cc
  eval_map.cc
  plan_command.cc)
classmate_target_defaults(classmate)
target_link_libraries(classmate PRIVATE classmate_world)
target_link_libraries(classmate PRIVATE classmate_sim)
target_link_libraries(classmate PRIVATE classmate_slam classmate_io classmate_eval classmate_nav classmate_cli_config yaml-cpp)
