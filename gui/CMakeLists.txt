# The console: thin Qt widgets and VTK views over the engine.
set(CMAKE_AUTOMOC ON)
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets LinguistTools)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral FiltersSources
  GUISupportQt InteractionStyle RenderingAnnotation RenderingCore RenderingFreeType
  RenderingOpenGL2)

# Translations (gui/language.h): lrelease compiles the .ts files into .qm,
# embedded as the resource ":/i18n/classmate_<lang>.qm".
set(CLASSMATE_TS_FILES ${PROJECT_SOURCE_DIR}/translations/classmate_zh_CN.ts)
set_source_files_properties(${CLASSMATE_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR}/i18n)
qt5_add_translation(CLASSMATE_QM_FILES ${CLASSMATE_TS_FILES})
set(qrc_entries "")
foreach(qm IN LISTS CLASSMATE_QM_FILES)
  get_filename_component(qm_name ${qm} NAME)
  string(APPEND qrc_entries "    <file alias=\"${qm_name}\">${qm}</file>\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/classmate_translations.qrc
  "<RCC>\n  <qresource prefix=\"/i18n\">\n${qrc_entries}  </qresource>\n</RCC>\n")
qt5_add_resources(CLASSMATE_QRC_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/classmate_translations.qrc)

classmate_library(classmate_gui
  SOURCES
    language.cc
    ${CLASSMATE_QRC_SOURCES}
    palette.cc
    vtk_view_util.cc
    scale_bar.cc
    occupancy_layer.cc
    ground_truth_layer.cc
    world_geometry.cc
    map_interactor_style.cc
    map_view_2d.cc
    cloud_layer.cc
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
    responsiveness_probe.cc
    mapping_bench.cc
    orbit_bench.cc
    guarded_application.cc
    navigation_session.cc
    navigation_toolbar.cc
    connect_dialog.cc
    edited_map.cc
    safety_banner.cc
    site_autosave.cc
    site_document.cc
    site_layer.cc
    site_panel.cc
    site_tool.cc
    site_toolbar.cc
    detection_markers.cc
    detection_layer.cc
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
    connect_dialog.h
    safety_banner.h
    site_autosave.h
    site_document.h
    site_panel.h
    site_tool.h
    site_toolbar.h
  PUBLIC_DEPS classmate_world classmate_slam classmate_localization classmate_nav classmate_cloud classmate_perception classmate_io classmate_net Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE_DEPS classmate_net_sim)
vtk_module_autoinit(TARGETS classmate_gui MODULES ${VTK_LIBRARIES})

add_executable(classmate-console main.cc)
classmate_target_defaults(classmate-console)
target_link_libraries(classmate-console PRIVATE classmate_gui)
target_compile_definitions(classmate-console PRIVATE
  CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}"
  CLASSMATE_VERSION="${PROJECT_VERSION}")
