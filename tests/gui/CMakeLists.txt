# GUI tests need a display: CTest runs them under xvfb-run (Mesa llvmpipe),
# one CTest entry per suite, one at a time (RESOURCE_LOCK: parallel
# `xvfb-run -a` can pick the same display, and two consoles mapping at once
# would starve each other on two cores).
# Screenshots are kept in ${PROJECT_BINARY_DIR}/tests/gui/screenshots.
find_program(XVFB_RUN xvfb-run REQUIRED)
# No window: the places-and-zones document and the map tools.
classmate_test(gui_unit_test SOURCES site_document_test.cc translation_test.cc world_geometry_test.cc DEPS classmate_gui)
find_package(Qt5 5.15 REQUIRED COMPONENTS Test LinguistTools)
target_link_libraries(gui_unit_test PRIVATE Qt5::Test)
target_compile_definitions(gui_unit_test PRIVATE
  CLASSMATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CLASSMATE_LUPDATE="$<TARGET_FILE:Qt5::lupdate>")
add_executable(gui_test
  gui_test_main.cc
  gui_test_util.cc
  screenshot_checks.cc
  robot_daemon.cc
  console_screenshot_test.cc
  live_console_test.cc
  slam_console_test.cc
  map_checks.cc
  map_console_fixture.cc
  map_console_test.cc
  remote_console_test.cc
  navigation_console_test.cc
  perception_console_test.cc
  language_console_test.cc
  site_recovery_test.cc
  teacher_flow_test.cc)
classmate_target_defaults(gui_test)
target_include_directories(gui_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
target_link_libraries(gui_test PRIVATE classmate_gui GTest::gtest Qt5::Test)
target_compile_options(gui_test PRIVATE -Wno-null-dereference)  # Boost.Asio, see net/
target_compile_definitions(gui_test PRIVATE
  CLASSMATE_RESOURCES_DIR="${CLASSMATE_RESOURCES_DIR}"
  CLASSMATE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  CLASSMATE_CONSOLE_BINARY="$<TARGET_FILE:classmate-console>")
add_dependencies(gui_test classmate-console classmate-robot)

foreach(suite IN ITEMS ConsoleScreenshot ConsoleCommandLine LiveConsole SlamConsole MapConsole RemoteConsole NavigationConsole PerceptionConsole LanguageConsole SafetyBannerAlerts SiteRecovery TeacherFlow)
  add_test(NAME gui_${suite}
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:gui_test> --gtest_filter=${suite}.*)
  set_tests_properties(gui_${suite} PROPERTIES TIMEOUT 400 LABELS gui RESOURCE_LOCK xvfb_console)
endforeach()
# These measure rates (redraws, scans the engine processed): alone on the machine.
set_tests_properties(gui_LiveConsole gui_SlamConsole PROPERTIES RUN_SERIAL TRUE)
# Maps, saves, localizes, continues and starts a console process of its own.
set_tests_properties(gui_MapConsole PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
# Maps the room, goes places, restarts: the whole teacher flow (a few minutes).
set_tests_properties(gui_TeacherFlow PROPERTIES RUN_SERIAL TRUE TIMEOUT 900)
