#pragma once
// Keyboard driving: while the window is active and this console holds the
// lease, the arrow keys drive the robot (20 Hz velocity commands with a short
// expiry, so a frozen console stops the robot); Space engages the e-stop.

#include <QObject>
#include <QTimer>

namespace classmate::gui {

class ConsoleController;

class Teleop : public QObject {
  Q_OBJECT
 public:
  /// Drives the robot of whatever session `controller` runs.
  Teleop(ConsoleController* controller, QWidget* window);

  double max_linear = 0.35;   ///< m/s with Up held
  double max_angular = 0.9;   ///< rad/s with Left/Right held

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void Send();

  ConsoleController* controller_;
  QWidget* window_;
  QTimer timer_;
  bool up_ = false, down_ = false, left_ = false, right_ = false;
  bool was_moving_ = false;
};

}  // namespace classmate::gui
