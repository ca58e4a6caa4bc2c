// classmate-console: the teacher's and engineer's console.
//   classmate-console [--world FILE] [--screenshot OUT.png [--after SECONDS]]
// With no display, run it under `xvfb-run -a`.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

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

}  // namespace

int main(int argc, char** argv) {
  // VTK's Qt widget needs its OpenGL format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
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
  parser.addOptions({world_opt, shot_opt, after_opt, size_opt});
  parser.process(app);

  classmate::gui::MainWindow window(worlds_dir);
  const QStringList size = parser.value(size_opt).split('x');
  if (size.size() != 2 || size[0].toInt() < 200 || size[1].toInt() < 200) {
    std::fprintf(stderr, "classmate-console: --size expects WxH, e.g. 1400x800\n");
    return 2;
  }
  window.resize(size[0].toInt(), size[1].toInt());
  window.show();
  const bool loaded = window.OpenWorld(parser.value(world_opt));
  if (!loaded) std::fprintf(stderr, "classmate-console: %s\n", qPrintable(window.lastError()));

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
  return app.exec();
}
