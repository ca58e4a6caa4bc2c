// classmate-console: the teacher's and engineer's console.
//   classmate-console [--world FILE] [--robot HOST:PORT] [--no-robot]
//                     [--screenshot OUT.png [--after SECONDS]]
// By default it starts the built-in simulated robot in the world and connects
// to it over the robot protocol; --robot connects to another robot instead
// (pairing key from --pairing-key or $CLASSMATE_PAIRING_KEY).
// With no display, run it under `xvfb-run -a`.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QMetaEnum>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <new>

#include "engine/world/world.h"
#include "gui/robot_link.h"

#include "gui/main_window.h"
#include "gui/screenshot.h"

namespace {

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

// An exception must not cross Qt's event loop: one thrown by a slot or an
// event handler would abort the console. Every event passes through notify(),
// so catching there turns it into a message naming what failed; the event is
// dropped and the console carries on.
class GuardedApplication : public QApplication {
 public:
  using QApplication::QApplication;

  /// Also shows each caught error to the user (the window's banner).
  std::function<void(const QString&)> on_error;

  bool notify(QObject* receiver, QEvent* event) override {
    try {
      return QApplication::notify(receiver, event);
    } catch (const std::bad_alloc&) {
      Report(receiver, event, "out of memory");
    } catch (const std::exception& e) {
      Report(receiver, event, QString::fromStdString(e.what()));
    }
    return false;
  }

 private:
  void Report(QObject* receiver, QEvent* event, const QString& what) {
    const char* type = QMetaEnum::fromType<QEvent::Type>().valueToKey(event->type());
    const QString message = QString("%1 failed on a %2 event: %3")
                                .arg(receiver->metaObject()->className(),
                                     type ? QString(type) : QString::number(event->type()), what);
    std::fprintf(stderr, "classmate-console: %s\n", qPrintable(message));
    if (on_error) on_error(message);
  }
};

}  // namespace

// A function-try-block: whatever escapes the start-up or the shut-down (the
// event loop itself is guarded above) is a message and exit status 1.
int main(int argc, char** argv) try {
  // VTK's Qt widget needs its OpenGL format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  GuardedApplication app(argc, argv);
  QApplication::setApplicationName("classmate-console");
  QApplication::setApplicationVersion(CLASSMATE_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Classmate console: map, localize and run classroom robots.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QString worlds_dir = ResourcesDir() + "/worlds";
  QCommandLineOption world_opt("world", "World file to show (default: classroom).", "FILE",
                               worlds_dir + "/classroom.yaml");
  QCommandLineOption shot_opt("screenshot", "Render the window to OUT.png and exit.", "OUT.png");
  QCommandLineOption after_opt("after", "Seconds to wait before the screenshot (default 1).",
                               "SECONDS", "1");
  QCommandLineOption size_opt("size", "Window size (default 1400x800).", "WxH", "1400x800");
  QCommandLineOption robot_opt("robot", "Connect to the robot at HOST:PORT instead of the built-in one.",
                               "HOST:PORT");
  QCommandLineOption key_opt("pairing-key", "Pairing key of --robot (default: $CLASSMATE_PAIRING_KEY).",
                             "KEY");
  QCommandLineOption no_robot_opt("no-robot", "Show the world only; start no robot.");
  QCommandLineOption seed_opt("seed", "Random seed of the built-in robot's simulator.", "N", "1");
  parser.addOptions({world_opt, shot_opt, after_opt, size_opt, robot_opt, key_opt, no_robot_opt,
                     seed_opt});
  parser.process(app);

  classmate::gui::MainWindow window(worlds_dir);
  app.on_error = [&window](const QString& message) { window.ShowError(message); };
  const QStringList size = parser.value(size_opt).split('x');
  if (size.size() != 2 || size[0].toInt() < 200 || size[1].toInt() < 200) {
    std::fprintf(stderr, "classmate-console: --size expects WxH, e.g. 1400x800\n");
    return 2;
  }
  window.resize(size[0].toInt(), size[1].toInt());
  window.show();
  const bool loaded = window.OpenWorld(parser.value(world_opt));
  if (!loaded) std::fprintf(stderr, "classmate-console: %s\n", qPrintable(window.lastError()));

  // The robot: another one on the network, or the built-in simulated one.
  if (parser.isSet(robot_opt)) {
    const QStringList hp = parser.value(robot_opt).split(':');
    bool port_ok = false;
    const int port = hp.size() == 2 ? hp[1].toInt(&port_ok) : 0;
    if (!port_ok || port <= 0 || port > 65535) {
      std::fprintf(stderr, "classmate-console: --robot expects HOST:PORT\n");
      return 2;
    }
    classmate::net::ClientConfig link;
    link.name = "classmate-console";
    link.host = hp[0].toStdString();
    link.port = static_cast<std::uint16_t>(port);
    link.pairing_key = parser.isSet(key_opt)
                           ? parser.value(key_opt).toStdString()
                           : qEnvironmentVariable("CLASSMATE_PAIRING_KEY").toStdString();
    const classmate::Rigid2 map_from_odom =
        window.currentWorld() ? window.currentWorld()->robot_start : classmate::Rigid2();
    window.AttachRobot(std::make_unique<classmate::gui::RobotLink>(link), map_from_odom);
  } else if (!parser.isSet(no_robot_opt) && loaded) {
    window.StartBuiltinRobot(parser.value(seed_opt).toULongLong());
  }

  if (parser.isSet(shot_opt)) {
    bool ok = false;
    const double after = parser.value(after_opt).toDouble(&ok);
    if (!ok || after < 0) {
      std::fprintf(stderr, "classmate-console: --after expects seconds\n");
      return 2;
    }
    const QString out = parser.value(shot_opt);
    int exit_code = 0;
    QTimer::singleShot(static_cast<int>(after * 1000), &window, [&] {
      const QString error = classmate::gui::SavePngAtomically(classmate::gui::GrabWindow(&window), out);
      if (!error.isEmpty()) {
        std::fprintf(stderr, "classmate-console: cannot write %s: %s\n", qPrintable(out),
                     qPrintable(error));
        exit_code = 1;
      }
      QApplication::exit(exit_code);
    });
  }
  const int code = app.exec();
  app.on_error = nullptr;  // the window goes first
  window.DetachRobot();    // stop the link before the robot it talks to
  return code;
} catch (const std::bad_alloc&) {
  std::fprintf(stderr, "classmate-console: out of memory\n");
  return 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "classmate-console: failed: %s\n", e.what());
  return 1;
}
