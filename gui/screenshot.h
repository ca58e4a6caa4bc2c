#pragma once

#include <QImage>
#include <QString>

class QWidget;

namespace classmate::gui {

/// Renders a window, its VTK views included, into an image.
QImage GrabWindow(QWidget* window);

/// Writes the image as PNG atomically (a partial file never replaces a good one).
/// @return an empty string on success, otherwise the error.
QString SavePngAtomically(const QImage& image, const QString& path);

}  // namespace classmate::gui
