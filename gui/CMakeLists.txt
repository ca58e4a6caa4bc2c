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
    map_view_2d.cc
    scene_view_3d.cc
    screenshot.cc
    main_window.cc
    # Headers with Q_OBJECT, for automoc:
    map_view_2d.h
    scene_view_3d.h
    main_window.h
  PUBLIC_DEPS classmate_world Qt5::Widgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS classmate_gui MODULES ${VTK_LIBRARIES})

add_executable(classmate-console main.cc)
classmate_target_defaults(classmate-console)
target_link_libraries(classmate-console PRIVATE classmate_gui)
target_compile_definitions(classmate-console PRIVATE
  CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}"
  CLASSMATE_VERSION="${PROJECT_VERSION}")
