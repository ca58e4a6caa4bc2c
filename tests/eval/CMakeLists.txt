classmate_test(eval_test
  SOURCES
    trajectory_error_test.cc
    map_score_test.cc
  DEPS classmate_eval classmate_world)
