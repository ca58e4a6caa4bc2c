#pragma once
// The robot's camera: the latest colour image, scaled to fit, aspect kept.

#include <QImage>
#include <QWidget>

namespace classmate {
struct RgbdFrame;
}

namespace classmate::gui {

class CameraView : public QWidget {
  Q_OBJECT
 public:
  explicit CameraView(QWidget* parent = nullptr);
  void SetFrame(const RgbdFrame& frame);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {320, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  double stamp_ = 0.0;
};

}  // namespace classmate::gui
