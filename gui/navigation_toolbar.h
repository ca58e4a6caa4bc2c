#pragma once
// Sending the robot somewhere: the goal tool (G: click on the map for the
// place, drag for the heading), Cancel (Esc), and a line that says what the
// navigator is doing in plain words. A goal in a wall or a zone is refused
// before the robot moves, with the reason.

#include <QLabel>
#include <QToolBar>
#include <Eigen/Core>

#include "engine/nav/navigator.h"

namespace classmate::gui {

class ConsoleController;
class MapView2D;

class NavigationToolbar : public QToolBar {
  Q_OBJECT
 public:
  NavigationToolbar(ConsoleController* controller, MapView2D* view, QWidget* parent = nullptr);

  QAction* goalAction() const { return goal_; }
  QAction* cancelAction() const { return cancel_; }
  /// What the line says now.
  QString statusText() const { return label_->text(); }
  /// Sends the robot to a map-frame pose (what a goal click does).
  nav::MissionStatus GoTo(double x, double y, double heading);
  /// A route or patrol of places (refused with the reason like a goal).
  nav::MissionStatus Start(const nav::Mission& mission);

  /// The words for a status.
  static QString Describe(const nav::MissionStatus& status);

 signals:
  /// A goal was refused or a mission ended badly: the reason, for a banner.
  void problem(QString message);

 private:
  void OnSessionStarted();
  void OnMission(const nav::MissionStatus& status);

  ConsoleController* controller_;
  MapView2D* view_;
  QAction* goal_;
  QAction* cancel_;
  QLabel* label_;
  Eigen::Vector3d goal_pose_ = Eigen::Vector3d::Zero();
  std::vector<nav::Goal> tour_;  // a route's or patrol's goals: the marker follows goal_index
};

}  // namespace classmate::gui
