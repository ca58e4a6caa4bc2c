# `classmate`: the command-line front of the engine (sim, slam, eval, ...).
add_executable(classmate
  main.cc
  world_command.cc)
classmate_target_defaults(classmate)
target_link_libraries(classmate PRIVATE classmate_world)
