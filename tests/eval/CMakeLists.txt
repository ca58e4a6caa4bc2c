classmate_test(eval_test
  SOURCES
    trajectory_error_test.cc
    map_score_test.cc
    eval_cli_test.cc
  DEPS classmate_eval classmate_io classmate_world)
# eval_cli_test runs the classmate executable.
add_dependencies(eval_test classmate)
