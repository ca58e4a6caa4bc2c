classmate_test(experiment_test
  SOURCES
    tiny_navigator.cc
    geometry_test.cc
    free_space_test.cc
    trial_monitor_test.cc
    trial_runner_test.cc
    trial_sampler_test.cc
    navigation_experiment_test.cc
    barn_test.cc
    experiment_cli_test.cc
  DEPS classmate_experiment classmate_cli_experiment classmate_world)
