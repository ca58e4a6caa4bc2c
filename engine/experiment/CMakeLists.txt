# Headless, reproducible navigation experiments (docs/experiments.md): the
# simulated robot, SLAM's map and localizer, a navigator, scored against the
# world's ground truth. Plain C++: no Qt, no sockets (the robot's safety layer
# comes in through BaseGuard).
classmate_library(classmate_experiment
  SOURCES
    geometry.cc
    static_obstacles.cc
    free_space.cc
    trial_monitor.cc
    trial_runner.cc
    trial_sampler.cc
    mapping_run.cc
    navigation_experiment.cc
    barn_course.cc
    barn_run.cc
    report_json.cc
    localization_experiment.cc
    detection_dataset.cc
    detection_experiment.cc
  PUBLIC_DEPS classmate_perception classmate_localization classmate_sim classmate_slam classmate_nav classmate_eval classmate_world classmate_common Eigen3::Eigen)
