# The console: thin Qt widgets and VTK views over the engine.
set(CMAKE_AUTOMOC ON)
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral FiltersSources
  GUISupportQt InteractionStyle RenderingAnnotation RenderingCore RenderingFreeType
  RenderingOpenGL2)

classmate_library(classmate_gui
  SOURCES
    palette.cc
    vtk_view_util.cc
    scale_bar.cc
    occupancy_layer.cc
    ground_truth_layer.cc
    world_geometry.cc
    map_interactor_style.cc
    map_view_2d.cc
    scene_view_3d.cc
    screenshot.cc
    camera_view.cc
    robot_link.cc
    snapshot_bridge.cc
    redraw_throttle.cc
    console_controller.cc
    console_controller_maps.cc
    map_session.cc
    map_job.cc
    recent_maps.cc
    slam_status.cc
    robot_toolbar.cc
    map_menu.cc
    mode_toolbar.cc
    main_window.cc
    teleop.cc
    scripted_drive.cc
    thread_cpu.cc
    mapping_bench.cc
    guarded_application.cc
    navigation_session.cc
    navigation_toolbar.cc
    # Headers with Q_OBJECT, for automoc:
    map_view_2d.h
    scene_view_3d.h
    camera_view.h
    robot_link.h
    snapshot_bridge.h
    redraw_throttle.h
    console_controller.h
    map_job.h
    robot_toolbar.h
    map_menu.h
    mode_toolbar.h
    main_window.h
    teleop.h
    scripted_drive.h
    mapping_bench.h
    navigation_session.h
    navigation_toolbar.h
  PUBLIC_DEPS classmate_world classmate_slam classmate_nav classmate_net Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE_DEPS classmate_net_sim)
vtk_module_autoinit(TARGETS classmate_gui MODULES ${VTK_LIBRARIES})

add_executable(classmate-console main.cc)
classmate_target_defaults(classmate-console)
target_link_libraries(classmate-console PRIVATE classmate_gui)
target_compile_definitions(classmate-console PRIVATE
  CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}"
  CLASSMATE_VERSION="${PROJECT_VERSION}")
