#pragma once
// The robot's camera: the latest colour image, scaled to fit, aspect kept;
// with perception running, the frame it perceived with the detector's boxes
// (class and confidence) drawn on it — the boxes are always on the image they
// were found in, at perception's rate (the plain frames pause meanwhile).

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>
#include <vector>

#include "gui/detection_markers.h"

namespace classmate {
struct RgbdFrame;
}

namespace classmate::gui {

class CameraView : public QWidget {
  Q_OBJECT
 public:
  explicit CameraView(QWidget* parent = nullptr);
  /// A frame as it comes; skipped while annotated frames come (within 0.6 s).
  void SetFrame(const RgbdFrame& frame);
  /// The frame perception perceived and the detector's boxes on it.
  void ShowDetections(const RgbdFrame& frame, std::vector<CameraBox> boxes);
  void SetBoxesVisible(bool visible);
  const QImage& image() const { return image_; }
  std::size_t boxesShown() const { return boxes_visible_ ? boxes_.size() : 0; }
  QSize sizeHint() const override { return {320, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  bool Take(const RgbdFrame& frame);

  QImage image_;
  double stamp_ = 0.0;
  std::vector<CameraBox> boxes_;
  QElapsedTimer annotated_;  // since the last annotated frame
  bool boxes_visible_ = true;
};

}  // namespace classmate::gui
