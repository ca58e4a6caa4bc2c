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
    safety_guard_test.cc
    detection_experiment_test.cc
  DEPS classmate_experiment classmate_cli_experiment classmate_net_sim classmate_world)

# The real navigator through the tool, once engine/nav has it (as cli/CMakeLists.txt decides).
get_target_property(CLASSMATE_NAV_SOURCES classmate_nav SOURCES)
if("navigator.cc" IN_LIST CLASSMATE_NAV_SOURCES)
  classmate_test(experiment_e2e_test
    SOURCES navigator_e2e_test.cc tiny_navigator.cc
    DEPS classmate_experiment classmate_world)
  add_dependencies(experiment_e2e_test classmate)
endif()
