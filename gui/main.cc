// classmate-console: the teacher's and engineer's console.
//   classmate-console [--world FILE] [--robot HOST:PORT] [--no-robot] [--ground-truth]
//                     [--screenshot OUT.png [--after SECONDS]]
//                     [--bench-mapping SECONDS [--bench-cloud-points N] --bench-json OUT.json]
//                     [--cloud ROOM.ply [--bench-orbit SECONDS --bench-json OUT.json]]
//                     [--map FILE [--mode localization|navigation|continue]]
// By default it starts the built-in simulated robot in the world (the
// classroom) and maps it with the SLAM engine; --robot connects to another
// robot instead (pairing key from --pairing-key or $CLASSMATE_PAIRING_KEY)
// and needs no world. --map starts localized on a saved map (or, with
// --mode continue, continuing a .cmap). With no display, run it under
// `xvfb-run -a`.

#include <QCommandLineParser>
#include <QEventLoop>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QStandardPaths>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>

#include "engine/io/ply_file.h"
#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "gui/console_controller.h"
#include "gui/guarded_application.h"
#include "gui/language.h"
#include "gui/main_window.h"
#include "gui/mapping_bench.h"
#include "gui/orbit_bench.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"

namespace {

using classmate::gui::ConsoleController;
using classmate::gui::MainWindow;

// Shipped resources: $CLASSMATE_RESOURCES, then the source tree this binary
// was built from, then the install prefix.
QString ResourcesDir() {
  const QString env = qEnvironmentVariable("CLASSMATE_RESOURCES");
  if (!env.isEmpty()) return env;
  if (QFileInfo::exists(QStringLiteral(CLASSMATE_RESOURCES_DIR))) {
    return QStringLiteral(CLASSMATE_RESOURCES_DIR);
  }
  return QCoreApplication::applicationDirPath() + "/../share/classmate";
}

int Usage(const char* message) {
  std::fprintf(stderr, "classmate-console: %s\n", message);
  return 2;
}

}  // namespace

// A function-try-block: whatever escapes the start-up or the shut-down (the
// event loop itself is guarded) is a message and exit status 1.
int main(int argc, char** argv) try {
  // VTK's Qt widget needs its OpenGL format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  classmate::gui::GuardedApplication app(argc, argv);
  QApplication::setOrganizationName("Classmate");  // QSettings: ~/.config/Classmate/classmate-console.conf
  QApplication::setApplicationName("classmate-console");
  QApplication::setApplicationVersion(CLASSMATE_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Classmate console: map, localize and run classroom robots.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QString worlds_dir = ResourcesDir() + "/worlds";
  QCommandLineOption world_opt("world",
                               "World of the built-in robot (default: classroom); with --robot, the "
                               "ground truth to overlay (that robot's simulated world).",
                               "FILE");
  QCommandLineOption shot_opt("screenshot", "Render the window to OUT.png and exit.", "OUT.png");
  QCommandLineOption after_opt("after", "Seconds to wait before the screenshot (default 1).", "SECONDS", "1");
  QCommandLineOption size_opt("size", "Window size (default 1400x800).", "WxH", "1400x800");
  QCommandLineOption robot_opt("robot", "Connect to the robot at HOST:PORT instead of the built-in one.",
                               "HOST:PORT");
  QCommandLineOption key_opt("pairing-key", "Pairing key of --robot (default: $CLASSMATE_PAIRING_KEY).", "KEY");
  QCommandLineOption no_robot_opt("no-robot", "Show the world only (its ground truth); start no robot.");
  QCommandLineOption truth_opt("ground-truth", "Start with the world's ground truth overlaid on the SLAM map.");
  QCommandLineOption seed_opt("seed", "Random seed of the built-in robot's simulator.", "N", "1");
  QCommandLineOption bench_opt("bench-mapping",
                               "Drive the built-in robot round the classroom for SECONDS, measure "
                               "redraw rate and CPU use, write --bench-json and exit.",
                               "SECONDS");
  QCommandLineOption bench_json_opt("bench-json", "Where --bench-mapping writes its figures.", "OUT.json",
                                    "bench_console.json");
  QCommandLineOption bench_cloud_opt("bench-cloud-points",
                                     "With --bench-mapping: start measuring once the 3D view holds N points of "
                                     "the live 3D map (the robot drives meanwhile).",
                                     "N", "0");
  QCommandLineOption cloud_opt("cloud",
                               "Show this 3D map (a PLY point cloud, e.g. from `classmate cloud`) in the 3D view; "
                               "with --no-robot, nothing replaces it.",
                               "FILE.ply");
  QCommandLineOption orbit_opt("bench-orbit",
                               "Turn the 3D view round the cloud shown for SECONDS as fast as it renders, "
                               "measure its frame rate, write --bench-json and exit.",
                               "SECONDS");
  QCommandLineOption map_opt("map", "Start on this saved map (.cmap, or a ROS map_server .yaml).", "FILE");
  QCommandLineOption mode_opt("mode",
                              "With --map: localization (the default: the map stays as it is), navigation "
                              "(localization, and the robot may be sent places) or continue (continue "
                              "mapping it; a .cmap).",
                              "MODE", "localization");
  QCommandLineOption localizer_opt("localizer",
                                   "Localization on a saved map by scan matching (matcher, the default) or by "
                                   "seed 000's particle filter (particles).",
                                   "LOCALIZER", "matcher");
  QCommandLineOption layout_opt("layout",
                                "teacher (the map, places, big buttons) or engineer (every view); default: "
                                "the one last chosen in View > Layout, at first teacher.",
                                "LAYOUT");
  QCommandLineOption language_opt("language",
                                  "Language of the console: en or zh_CN (default: the one last chosen in "
                                  "View > Language; at first, the system's).",
                                  "CODE");
  QCommandLineOption detector_opt("detector",
                                  "The obstacle detector: a YOLO ONNX model (YOLOv5 or v8 output; class names "
                                  "one per line in FILE.names beside it), or none (the laser and the depth "
                                  "camera only). Default: the shipped classroom model.",
                                  "FILE.onnx");
  QCommandLineOption detector_input_opt("detector-input",
                                        "The detector's input size (a YOLO export is often 640x640).", "WxH",
                                        "320x240");
  parser.addOptions({detector_opt, detector_input_opt});
  parser.addOptions({world_opt, shot_opt, after_opt, size_opt, robot_opt, key_opt, no_robot_opt, truth_opt,
                     seed_opt, bench_opt, bench_json_opt, bench_cloud_opt, cloud_opt, orbit_opt, map_opt, mode_opt,
                     language_opt, layout_opt, localizer_opt});
  parser.process(app);

  const QStringList size = parser.value(size_opt).split('x');
  if (size.size() != 2 || size[0].toInt() < 200 || size[1].toInt() < 200) {
    return Usage("--size expects WxH, e.g. 1400x800");
  }
  // Seconds from an option: a number, at least 0 (or above 0 when `positive`).
  auto seconds_of = [&parser](const QCommandLineOption& option, bool positive, double* out) {
    bool number = false;
    *out = parser.value(option).toDouble(&number);
    return number && (positive ? *out > 0.0 : *out >= 0.0);
  };
  double shot_after = 0.0, bench_seconds = 0.0;
  if (parser.isSet(shot_opt) && !seconds_of(after_opt, false, &shot_after)) return Usage("--after expects seconds");
  if (parser.isSet(bench_opt) && !seconds_of(bench_opt, true, &bench_seconds)) {
    return Usage("--bench-mapping expects seconds");
  }
  if (parser.isSet(bench_opt) && (parser.isSet(robot_opt) || parser.isSet(no_robot_opt))) {
    return Usage("--bench-mapping runs on the built-in robot");
  }
  double orbit_seconds = 0.0;
  if (parser.isSet(orbit_opt) && !seconds_of(orbit_opt, true, &orbit_seconds)) {
    return Usage("--bench-orbit expects seconds");
  }
  if (parser.isSet(orbit_opt) && !parser.isSet(cloud_opt)) return Usage("--bench-orbit needs --cloud");
  if (parser.isSet(mode_opt) && !parser.isSet(map_opt)) return Usage("--mode needs --map");
  const QString mode_name = parser.value(mode_opt);
  if (mode_name != "localization" && mode_name != "navigation" && mode_name != "continue") {
    return Usage("--mode expects localization, navigation or continue");
  }
  if (parser.isSet(map_opt) && (parser.isSet(no_robot_opt) || parser.isSet(bench_opt))) {
    return Usage("--map needs a robot to localize or map (not --no-robot or --bench-mapping)");
  }

  const QString language = parser.isSet(language_opt) ? parser.value(language_opt) : classmate::gui::SavedLanguage();
  if (!classmate::gui::InstallLanguage(language)) return Usage("--language expects en or zh_CN");

  const QString localizer = parser.value(localizer_opt);
  if (localizer != "matcher" && localizer != "particles") return Usage("--localizer expects matcher or particles");

  classmate::perception::DetectorConfig detector;
  if (parser.value(detector_opt) != "none") {
    detector.model_path = (parser.isSet(detector_opt) ? parser.value(detector_opt)
                                                      : ResourcesDir() + "/models/classmate_detector.onnx")
                              .toStdString();
    const QStringList input = parser.value(detector_input_opt).split('x');
    bool w_ok = false, h_ok = false;
    detector.input_width = input.size() == 2 ? input[0].toInt(&w_ok) : 0;
    detector.input_height = input.size() == 2 ? input[1].toInt(&h_ok) : 0;
    if (!w_ok || !h_ok || detector.input_width < 32 || detector.input_height < 32) {
      return Usage("--detector-input expects WxH, e.g. 640x640");
    }
  }

  // Two cores: the detector's layers on both would delay the GUI thread's
  // frames; on one they cost next to nothing more (perception::SetDetectorThreads).
  classmate::perception::SetDetectorThreads(1);

  ConsoleController controller;  // outlives the window
  controller.SetParticleLocalizer(localizer == "particles");
  controller.SetDetector(detector);
  MainWindow window(&controller, worlds_dir);
  app.on_error = [&window](const QString& message) { window.ShowError(message); };
  window.resize(size[0].toInt(), size[1].toInt());
  if (parser.isSet(layout_opt) && parser.value(layout_opt) != "teacher" && parser.value(layout_opt) != "engineer") {
    return Usage("--layout expects teacher or engineer");
  }
  // Scripted runs (screenshots, the benchmark) show every view unless asked.
  const bool scripted = parser.isSet(shot_opt) || parser.isSet(bench_opt) || parser.isSet(orbit_opt);
  window.SetLayout(parser.isSet(layout_opt)
                       ? (parser.value(layout_opt) == "teacher" ? classmate::gui::ConsoleLayout::kTeacher
                                                                : classmate::gui::ConsoleLayout::kEngineer)
                   : scripted ? classmate::gui::ConsoleLayout::kEngineer
                              : MainWindow::SavedLayout(),
                   /*remember=*/!scripted);
  window.show();
  // Unsaved places and zones survive a crash (not for scripted runs, which must not ask).
  if (!scripted) {
    controller.EnableAutosave(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                              "/recovery.site.yaml");
    window.OfferRecovery();
  }

  // A remote robot needs no world; the built-in one runs in one.
  const bool remote = parser.isSet(robot_opt);
  if (!remote || parser.isSet(world_opt)) {
    const QString world = parser.isSet(world_opt) ? parser.value(world_opt) : worlds_dir + "/classroom.yaml";
    if (!controller.OpenWorld(world)) std::fprintf(stderr, "classmate-console: %s\n", qPrintable(controller.lastError()));
  }
  // Without a robot the world is all there is to show.
  // (Unless a saved 3D map is what is to be shown.)
  window.SetGroundTruthVisible(parser.isSet(truth_opt) || (parser.isSet(no_robot_opt) && !parser.isSet(cloud_opt)));
  // The session starts on the map (before the robot, whose first scan it meets).
  if (parser.isSet(map_opt)) {
    const auto mode = mode_name == "continue" ? classmate::slam::SlamMode::kContinueMapping
                                              : classmate::slam::SlamMode::kLocalization;
    // Read off the GUI thread; the window draws meanwhile.
    bool opened = false;
    QEventLoop reading;
    QObject::connect(&controller, &ConsoleController::mapOpened, &reading, [&opened] { opened = true; });
    QObject::connect(&controller, &ConsoleController::mapStateChanged, &reading, [&] {
      if (!controller.mapBusy()) reading.quit();
    });
    if (controller.OpenMap(parser.value(map_opt), mode, mode_name == "navigation") && controller.mapBusy()) {
      reading.exec();
    }
    if (!opened) {
      std::fprintf(stderr, "classmate-console: %s\n", qPrintable(controller.lastError()));
      return 1;
    }
  }

  if (remote) {
    const QStringList hp = parser.value(robot_opt).split(':');
    bool port_ok = false;
    const int port = hp.size() == 2 ? hp[1].toInt(&port_ok) : 0;
    if (!port_ok || port <= 0 || port > 65535) return Usage("--robot expects HOST:PORT");
    classmate::net::ClientConfig link;
    link.name = "classmate-console";
    link.host = hp[0].toStdString();
    link.port = static_cast<std::uint16_t>(port);
    link.pairing_key = parser.isSet(key_opt) ? parser.value(key_opt).toStdString()
                                             : qEnvironmentVariable("CLASSMATE_PAIRING_KEY").toStdString();
    // With a world given, the robot is that world's simulated robot: anchor
    // the map at its start so that the ground truth lines up.
    const classmate::Rigid2 anchor = controller.world() ? controller.world()->robot_start : classmate::Rigid2();
    controller.ConnectToRobot(link, anchor);
  } else if (!parser.isSet(no_robot_opt) && controller.world()) {
    controller.StartBuiltinRobot(parser.value(seed_opt).toULongLong());
  }

  if (parser.isSet(cloud_opt)) {
    try {
      window.sceneView()->ShowCloud(std::make_shared<const std::vector<classmate::ColouredPoint>>(
          classmate::io::ReadPly(parser.value(cloud_opt).toStdString())));
    } catch (const std::exception& e) {  // io::PlyError names the file and what is wrong
      std::fprintf(stderr, "classmate-console: %s\n", e.what());
      return 1;
    }
  }
  std::unique_ptr<classmate::gui::OrbitBench> orbit;
  if (parser.isSet(orbit_opt)) {
    orbit = std::make_unique<classmate::gui::OrbitBench>(&window, orbit_seconds, parser.value(bench_json_opt));
    QTimer::singleShot(1000, orbit.get(), [&orbit] { orbit->Start(); });  // the window is drawn first
  }
  std::unique_ptr<classmate::gui::MappingBench> bench;
  if (parser.isSet(bench_opt)) {
    if (!controller.builtinRobotRunning()) return Usage("--bench-mapping: the built-in robot did not start");
    bool points_ok = false;
    const qulonglong cloud_points = parser.value(bench_cloud_opt).toULongLong(&points_ok);
    if (!points_ok) return Usage("--bench-cloud-points expects a number of points");
    bench = std::make_unique<classmate::gui::MappingBench>(&controller, &window, bench_seconds,
                                                           parser.value(bench_json_opt), cloud_points);
    bench->Start();
  }

  int exit_code = 0;
  if (parser.isSet(shot_opt)) {
    const QString out = parser.value(shot_opt);
    QTimer::singleShot(static_cast<int>(shot_after * 1000), &window, [&] {
      // What the status line says, for scripts and tests that look at the picture.
      std::printf("status: %s\nmap: %s\n", qPrintable(window.slamStatusText()), qPrintable(window.mapStatusText()));
      std::fflush(stdout);
      const QString error = classmate::gui::SavePngAtomically(classmate::gui::GrabWindow(&window), out);
      if (!error.isEmpty()) {
        std::fprintf(stderr, "classmate-console: cannot write %s: %s\n", qPrintable(out), qPrintable(error));
        exit_code = 1;
      }
      QApplication::exit(exit_code);
    });
  }
  const int code = app.exec();
  app.on_error = nullptr;  // the window goes first
  bench.reset();
  orbit.reset();
  controller.Stop();  // the link stops before the engine it feeds and the robot it talks to
  return code;
} catch (const std::bad_alloc&) {
  std::fprintf(stderr, "classmate-console: out of memory\n");
  return 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "classmate-console: failed: %s\n", e.what());
  return 1;
}
