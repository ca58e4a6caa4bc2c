#include "gui/navigation_toolbar.h"

#include <QAction>

#include "gui/console_controller.h"
#include "gui/map_view_2d.h"
#include "gui/navigation_session.h"

namespace classmate::gui {

NavigationToolbar::NavigationToolbar(ConsoleController* controller, MapView2D* view, QWidget* parent)
    : QToolBar(tr("Navigation"), parent), controller_(controller), view_(view) {
  setObjectName("navigation_toolbar");
  goal_ = addAction(tr("Go to"));
  goal_->setCheckable(true);
  goal_->setShortcut(QKeySequence(Qt::Key_G));
  goal_->setToolTip(tr("Send the robot somewhere (G): click on the map where it should go, drag to choose "
                       "which way it faces"));
  cancel_ = addAction(tr("Cancel"));
  cancel_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancel_->setToolTip(tr("Cancel the robot's trip (Esc); it stops where it is"));
  cancel_->setEnabled(false);
  label_ = new QLabel(tr("No trip"), this);
  label_->setObjectName("navigation_status");
  label_->setMargin(4);
  addWidget(label_);

  connect(goal_, &QAction::toggled, view_, &MapView2D::SetGoalTool);
  connect(view_, &MapView2D::goalToolChanged, goal_, &QAction::setChecked);  // a site tool took over
  connect(view_, &MapView2D::goalPicked, this, [this](double x, double y, double heading) {
    goal_->setChecked(false);  // one goal per click of the tool
    GoTo(x, y, heading);
  });
  connect(cancel_, &QAction::triggered, this, [this] {
    if (NavigationSession* nav = controller_->navigation()) nav->Cancel();
  });
  connect(controller_, &ConsoleController::sessionStarted, this, [this] { OnSessionStarted(); });
  OnSessionStarted();
}

void NavigationToolbar::OnSessionStarted() {
  if (NavigationSession* nav = controller_->navigation()) {
    connect(nav, &NavigationSession::missionChanged, this, &NavigationToolbar::OnMission, Qt::UniqueConnection);
  }
}

nav::MissionStatus NavigationToolbar::GoTo(double x, double y, double heading) {
  NavigationSession* nav = controller_->navigation();
  nav::MissionStatus status;
  if (nav == nullptr) {
    status.outcome = nav::Outcome::kUnreachable;
    status.reason = tr("no robot is connected").toStdString();
  } else {
    goal_pose_ = {x, y, heading};
    tour_.clear();
    status = nav->GoTo(Rigid2(x, y, heading));
  }
  OnMission(status);
  return status;
}

nav::MissionStatus NavigationToolbar::Start(const nav::Mission& mission) {
  NavigationSession* nav = controller_->navigation();
  nav::MissionStatus status;
  if (nav == nullptr || mission.goals.empty()) {
    status.outcome = nav::Outcome::kUnreachable;
    status.reason = tr("no robot is connected").toStdString();
  } else {
    const Rigid2& first = mission.goals.front().pose;
    goal_pose_ = {first.x, first.y, first.theta};
    tour_ = mission.goals;
    status = nav->Start(mission);
  }
  OnMission(status);
  return status;
}

QString NavigationToolbar::Describe(const nav::MissionStatus& s) {
  const QString why = QString::fromStdString(s.reason);
  switch (s.outcome) {
    case nav::Outcome::kIdle: return tr("No trip");
    case nav::Outcome::kActive:
      if (s.leaving_no_go_zone) return tr("Leaving a no-go zone first");
      if (!s.recovery.empty()) return tr("Finding a way (%1)").arg(QString::fromStdString(s.recovery));
      return tr("On the way: %1 m to go").arg(s.distance_remaining, 0, 'f', 1);
    case nav::Outcome::kReached: return tr("Arrived");
    case nav::Outcome::kCancelled: return tr("Trip cancelled");
    case nav::Outcome::kBlocked: return tr("Cannot get there: %1").arg(why);
    case nav::Outcome::kUnreachable: return tr("Cannot go there: %1").arg(why);
    case nav::Outcome::kStopped: return tr("Stopped: %1").arg(why);
  }
  return {};
}

void NavigationToolbar::OnMission(const nav::MissionStatus& status) {
  if (status.goal_index >= 0 && status.goal_index < static_cast<int>(tour_.size())) {
    const Rigid2& g = tour_[status.goal_index].pose;
    goal_pose_ = {g.x, g.y, g.theta};
  }
  label_->setText(Describe(status));
  cancel_->setEnabled(status.active());
  view_->ShowMission(status, goal_pose_);
  if (status.outcome == nav::Outcome::kUnreachable || status.outcome == nav::Outcome::kBlocked ||
      status.outcome == nav::Outcome::kStopped) {
    emit problem(Describe(status));
  }
}

}  // namespace classmate::gui
