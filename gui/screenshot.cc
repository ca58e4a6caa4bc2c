#include "gui/screenshot.h"

#include <QSaveFile>
#include <QWidget>

namespace classmate::gui {

QImage GrabWindow(QWidget* window) {
  // QWidget::grab() renders QOpenGLWidget children (QVTKOpenGLNativeWidget is
  // one) from their framebuffers, so this is what the user sees on screen.
  return window->grab().toImage().convertToFormat(QImage::Format_RGB32);
}

QString SavePngAtomically(const QImage& image, const QString& path) {
  if (image.isNull()) return QStringLiteral("nothing was rendered");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return file.errorString();
  if (!image.save(&file, "PNG")) {
    file.cancelWriting();
    return QStringLiteral("PNG encoding failed");
  }
  if (!file.commit()) return file.errorString();
  return {};
}

}  // namespace classmate::gui
