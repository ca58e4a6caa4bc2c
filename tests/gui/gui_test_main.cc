// One QApplication for every GUI test (VTK's OpenGL format first), with settings of its own.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  // The tests' settings (recent maps) are their own, never the user's.
  QApplication::setOrganizationName("ClassmateTests");
  QApplication::setApplicationName("gui_test");
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, CLASSMATE_BINARY_DIR "/tests/gui/settings");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
