#include "gui/navigation_session.h"

#include "net/client.h"

namespace classmate::gui {

void RegisterMissionMetaType() {
  static const int id = qRegisterMetaType<classmate::nav::MissionStatus>();
  (void)id;
}

NavigationSession::NavigationSession(net::RobotClient* client, nav::NavigatorConfig config, QObject* parent)
    : QObject(parent), client_(client) {
  RegisterMissionMetaType();
  connect(this, &NavigationSession::published, this, &NavigationSession::missionChanged, Qt::QueuedConnection);
  runtime_ = std::make_unique<nav::NavRuntime>(
      std::move(config),
      [this](const nav::Velocity2& v) { client_->SendVelocity(v.linear, v.angular, 150); },
      [this](const nav::MissionStatus& s) { emit published(s); });
}

NavigationSession::~NavigationSession() { runtime_.reset(); }

void NavigationSession::OnSnapshot(const slam::SlamSnapshot& snapshot) {
  std::shared_ptr<const OccupancyGrid> edited;
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    last_map_from_odom_ = snapshot.map_from_odom;
    if (snapshot.map && snapshot.map != last_map_) {
      last_map_ = snapshot.map;
      edited = edited_.Apply(last_map_);
    }
  }
  if (edited) {
    runtime_->SetMap(edited, snapshot.map_from_odom);
  } else {
    runtime_->SetMapFromOdom(snapshot.map_from_odom);
  }
}

void NavigationSession::SetMapEdits(const std::vector<nav::MapEdit>& edits) {
  std::shared_ptr<const OccupancyGrid> edited;
  Rigid2 map_from_odom;
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    edited_.SetEdits(edits);
    edited = edited_.Apply(last_map_);
    map_from_odom = last_map_from_odom_;
  }
  if (edited) runtime_->SetMap(edited, map_from_odom);
}

nav::MissionStatus NavigationSession::GoTo(const Rigid2& goal, const QString& name) {
  nav::Mission mission;
  mission.kind = name.isEmpty() ? nav::Mission::Kind::kPose : nav::Mission::Kind::kPlace;
  mission.goals.push_back({goal, name.toStdString(), 0.10, 10.0});
  return Start(mission);
}

void NavigationSession::SetTripsAllowed(bool allowed, const QString& why) {
  trips_allowed_ = allowed;
  trips_refused_why_ = why;
  if (!allowed && runtime_->status().active()) Cancel();
}

void NavigationSession::SetNeedsLocalization(bool needs) {
  needs_localization_ = needs;
  tracking_ = slam::TrackingState::kInitializing;  // until the (maybe new) localizer's next snapshot says
  lost_since_.invalidate();
}

void NavigationSession::OnTracking(slam::TrackingState state) {
  tracking_ = state;
  if (state != slam::TrackingState::kLost) {
    lost_since_.invalidate();
    return;
  }
  if (!needs_localization_ || !runtime_->status().active()) return;
  if (!lost_since_.isValid()) lost_since_.start();
  if (lost_since_.elapsed() >= static_cast<qint64>(lost_grace * 1000.0)) {
    OnRobotStopped(tr("the robot lost its place on the map"));
  }
}

nav::MissionStatus NavigationSession::Start(const nav::Mission& mission) {
  if (!trips_allowed_ || (needs_localization_ && tracking_ != slam::TrackingState::kTracking)) {
    nav::MissionStatus refused;
    refused.outcome = nav::Outcome::kUnreachable;
    refused.reason = (!trips_allowed_ ? trips_refused_why_
                                      : tr("the robot has not found its place on the map yet"))
                         .toStdString();
    return refused;
  }
  client_->AcquireLease();  // the robot takes commands from the lease holder only
  last_mission_ = mission;
  return runtime_->Start(mission);
}

void NavigationSession::Cancel() { runtime_->Cancel(); }
void NavigationSession::SetZones(const nav::ZoneSet& zones) { runtime_->SetZones(zones); }
void NavigationSession::OnRobotStopped(const QString& why) { runtime_->OnRobotStopped(why.toStdString()); }
void NavigationSession::SetLinkUp(bool up) { runtime_->SetLinkUp(up); }

void NavigationSession::OnRobotStatus(bool estop, const QString& estop_reason, bool protective_stop) {
  if (!protective_stop) protective_since_.invalidate();
  if (!runtime_->status().active()) return;
  if (estop) {
    OnRobotStopped(tr("e-stop: %1").arg(estop_reason));
    return;
  }
  if (!protective_stop) return;
  if (!protective_since_.isValid()) protective_since_.start();
  if (protective_since_.elapsed() >= static_cast<qint64>(protective_grace * 1000.0)) {
    OnRobotStopped(tr("protective stop: something stayed too close for %1 s").arg(protective_grace, 0, 'f', 0));
  }
}

}  // namespace classmate::gui
