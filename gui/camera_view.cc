#include "gui/camera_view.h"

#include <QPainter>

#include "engine/common/sensor_data.h"

namespace classmate::gui {

namespace {
constexpr qint64 kAnnotatedHoldMs = 600;  // plain frames wait this long after an annotated one
}

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

bool CameraView::Take(const RgbdFrame& frame) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  if (w <= 0 || h <= 0 || frame.rgb.size() != static_cast<std::size_t>(w) * h * 3) return false;
  // QImage borrows the buffer; copy() makes the image own its pixels.
  image_ = QImage(frame.rgb.data(), w, h, 3 * w, QImage::Format_RGB888).copy();
  stamp_ = frame.stamp;
  return true;
}

void CameraView::SetFrame(const RgbdFrame& frame) {
  if (boxes_visible_ && annotated_.isValid() && annotated_.elapsed() < kAnnotatedHoldMs) return;
  if (!Take(frame)) return;
  boxes_.clear();
  update();
}

void CameraView::ShowDetections(const RgbdFrame& frame, std::vector<CameraBox> boxes) {
  if (!boxes_visible_) return;  // the plain stream is smoother
  if (!Take(frame)) return;
  boxes_ = std::move(boxes);
  annotated_.start();
  update();
}

void CameraView::SetBoxesVisible(bool visible) {
  boxes_visible_ = visible;
  if (!visible) boxes_.clear();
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
  const QRect target(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2),
                     fitted);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  // The boxes, from the frame's pixels into the widget's.
  const double sx = double(target.width()) / image_.width(),
               sy = double(target.height()) / image_.height();
  QFont font = p.font();
  font.setBold(true);
  p.setFont(font);
  const QFontMetrics metrics(font);
  for (const CameraBox& b : boxes_) {
    const QRectF r(target.x() + b.box.x() * sx, target.y() + b.box.y() * sy, b.box.width() * sx,
                   b.box.height() * sy);
    const QColor c(b.colour.r, b.colour.g, b.colour.b);
    p.setPen(QPen(c, b.person ? 3.0 : 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    // The label on a filled tab above the box (inside it at the image's top).
    const QSizeF text = metrics.size(Qt::TextSingleLine, b.label) + QSizeF(6, 2);
    QRectF tab(r.topLeft() - QPointF(0, text.height()), text);
    if (tab.top() < target.top()) tab.moveTop(r.top());
    p.fillRect(tab, c);
    p.setPen(Qt::black);
    p.drawText(tab, Qt::AlignCenter, b.label);
  }
  p.setPen(Qt::white);
  p.drawText(target.adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft,
             tr("t = %1 s").arg(stamp_, 0, 'f', 2));
}

}  // namespace classmate::gui
