# Scores of the engine's output against ground truth: trajectory error and
# map agreement (docs/evaluation.md).
classmate_library(classmate_eval
  SOURCES
    trajectory_error.cc
    map_score.cc
    reference_map.cc
  PUBLIC_DEPS classmate_io classmate_world classmate_common Eigen3::Eigen)
