classmate_test(localization_test
  SOURCES
    models_test.cc
    particle_filter_test.cc
    landmarks_test.cc
    landmark_keyframes_test.cc
    localization_cli_test.cc
    particle_localizer_test.cc
  DEPS classmate_localization classmate_sim classmate_world)
# localization_cli_test runs the classmate executable.
add_dependencies(localization_test classmate)
