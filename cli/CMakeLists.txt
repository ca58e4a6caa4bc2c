# `classmate`: the command-line front of the engine (sim, slam, eval, ...).
# The --config and --beam-model file formats are a library of their own so
# that tests and `classmate experiment` read them too.
classmate_library(classmate_cli_config
  SOURCES config_file.cc beam_model_file.cc
  PUBLIC_DEPS classmate_slam classmate_localization
  PRIVATE_DEPS yaml-cpp classmate_io)

add_executable(classmate
  main.cc
  world_command.cc
  sim_command.cc
  slam_command.cc
  slam_online.cc
  slam_visual.cc
  slam_config_command.cc
  eval_command.cc
  eval_relations.cc
  eval_ate.cc
  eval_map.cc
  eval_rgbd.cc
  eval_camera.cc
  calibrate_command.cc
  cloud_command.cc
  dataset_command.cc
  learn_beam_command.cc
  plan_command.cc)
classmate_target_defaults(classmate)
# `classmate dataset` writes PNG frames.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(classmate PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(classmate SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(classmate PRIVATE classmate_world)
target_link_libraries(classmate PRIVATE classmate_sim classmate_experiment classmate_perception)
target_link_libraries(classmate PRIVATE classmate_slam classmate_localization classmate_cloud classmate_rgbd classmate_io classmate_eval classmate_nav classmate_cli_config yaml-cpp)

# `classmate experiment`: its arguments and output, with any navigator
# (tests give one of their own), and the robot's safety layer as the guard
# between navigator and wheels (classmate_safety: plain C++, no sockets).
classmate_library(classmate_cli_experiment
  SOURCES experiment.cc experiment_navigation.cc experiment_barn.cc experiment_localization.cc experiment_detection.cc safety_guard.cc
  PUBLIC_DEPS classmate_experiment classmate_cli_config classmate_safety classmate_safety_sim
  PRIVATE_DEPS classmate_io classmate_world)
target_compile_definitions(classmate_cli_experiment PRIVATE CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}")

# The tool runs the real navigator, so the command is built only once
# engine/nav has the navigator's implementation (until then Navigator's
# methods are declared, not defined; the harness is built and tested anyway).
get_target_property(CLASSMATE_NAV_SOURCES classmate_nav SOURCES)
if("navigator.cc" IN_LIST CLASSMATE_NAV_SOURCES)
  target_sources(classmate PRIVATE experiment_main.cc)
  target_link_libraries(classmate PRIVATE classmate_cli_experiment)
  target_compile_definitions(classmate PRIVATE CLASSMATE_HAVE_NAVIGATOR)
else()
  message(STATUS "engine/nav has no navigator.cc yet: `classmate experiment` is not in the tool")
endif()
