#include "gui/camera_view.h"

#include <QPainter>

#include "engine/common/sensor_data.h"

namespace classmate::gui {

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void CameraView::SetFrame(const RgbdFrame& frame) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  if (w <= 0 || h <= 0 || frame.rgb.size() != static_cast<std::size_t>(w) * h * 3) return;
  // QImage borrows the buffer; copy() makes the image own its pixels.
  image_ = QImage(frame.rgb.data(), w, h, 3 * w, QImage::Format_RGB888).copy();
  stamp_ = frame.stamp;
  update();
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 32, 38));
  if (image_.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter, tr("no camera image"));
    return;
  }
  const QSize fitted = image_.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect target(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  p.setPen(Qt::white);
  p.drawText(target.adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft,
             tr("t = %1 s").arg(stamp_, 0, 'f', 2));
}

}  // namespace classmate::gui
