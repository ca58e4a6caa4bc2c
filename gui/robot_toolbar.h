#pragma once
// The robot's toolbar: release the stop (the STOP button is the window's),
// control lease buttons, the link state and the robot's own status. Commands
// go through the controller's link (thread-safe client calls).

#include <QToolBar>

class QLabel;

namespace classmate::gui {

class ConsoleController;
struct LiveStatus;

class RobotToolbar : public QToolBar {
  Q_OBJECT
 public:
  RobotToolbar(ConsoleController* controller, QWidget* parent);

  void ShowLinkState(const QString& endpoint, const QString& state);
  void ShowStatus(const LiveStatus& status);
  QString linkText() const;

 private:
  ConsoleController* controller_;
  QLabel* link_label_ = nullptr;
  QLabel* robot_label_ = nullptr;
};

}  // namespace classmate::gui
