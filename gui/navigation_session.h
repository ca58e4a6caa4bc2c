#pragma once
// The console's navigator (engine/nav NavRuntime) wired to a session: the
// link's io thread feeds it odometry and scans (through the RuntimeFeed),
// the SLAM engine's thread feeds it each snapshot's map and map_from_odom,
// and its 20 Hz thread drives the robot with expiring velocity commands
// under the control lease (docs/navigation.md, "Where it runs"). Its
// statuses reach the GUI thread as missionChanged(). One per session.

#include <QElapsedTimer>
#include <QObject>
#include <memory>
#include <mutex>

#include "engine/common/rigid2.h"
#include "engine/nav/nav_runtime.h"
#include "engine/slam/slam_snapshot.h"
#include "gui/edited_map.h"

namespace classmate::net {
class RobotClient;
}

namespace classmate::gui {

class NavigationSession : public QObject {
  Q_OBJECT
 public:
  /// `client` must outlive the session. Lives on the GUI thread.
  explicit NavigationSession(net::RobotClient* client, nav::NavigatorConfig config = {}, QObject* parent = nullptr);
  ~NavigationSession() override;  ///< stops the navigator (one stop command if it was driving)

  /// Engine thread: a new snapshot (the map is handed on only when it changed).
  void OnSnapshot(const slam::SlamSnapshot& snapshot);
  /// The navigator, for the feed's odometry and scans (thread-safe).
  nav::NavRuntime& runtime() { return *runtime_; }

  // GUI thread.
  /// Sends the robot to `goal` (map frame). Refused at once, with the
  /// reason in the returned status, when the goal is in a wall or a zone.
  nav::MissionStatus GoTo(const Rigid2& goal, const QString& name = {});
  nav::MissionStatus Start(const nav::Mission& mission);
  /// The mission last asked for (GUI thread).
  const nav::Mission& lastMission() const { return last_mission_; }
  void Cancel();
  void SetZones(const nav::ZoneSet& zones);
  /// The teacher's map edits: the navigator plans on the map with them painted in.
  void SetMapEdits(const std::vector<nav::MapEdit>& edits);
  /// Whether trips may start now; refused ones carry `why`.
  void SetTripsAllowed(bool allowed, const QString& why = {});
  /// Trips need the localizer to know where the robot is: none starts
  /// until it tracks, and one under way stops once it has been lost for
  /// `lost_grace` seconds (a robot that does not know where it is must not
  /// drive on among children).
  void SetNeedsLocalization(bool needs);
  /// GUI thread: the localizer's state, from each snapshot.
  void OnTracking(slam::TrackingState state);
  double lost_grace = 2.0;
  /// The robot stopped by itself: the mission ends as stopped.
  void OnRobotStopped(const QString& why);
  /// The robot's status (10 Hz): an e-stop ends the mission at once; a
  /// protective stop (the robot braked for something close) only when it
  /// lasts `protective_grace` seconds — a child stepping past must not end
  /// the trip, the navigator drives on when the way is clear.
  void OnRobotStatus(bool estop, const QString& estop_reason, bool protective_stop);
  double protective_grace = 5.0;
  void SetLinkUp(bool up);
  nav::MissionStatus status() const { return runtime_->status(); }
  /// Where the camera sees obstacles the laser does not (thread-safe).
  std::vector<nav::DepthMark> cameraObstacles() const { return runtime_->CameraObstacles(); }

 signals:
  /// GUI thread: the mission's status after every change and at 2 Hz.
  void missionChanged(classmate::nav::MissionStatus status);
  /// Navigator thread: queued to missionChanged().
  void published(classmate::nav::MissionStatus status);

 private:
  net::RobotClient* client_;
  std::unique_ptr<nav::NavRuntime> runtime_;
  QElapsedTimer protective_since_;
  bool trips_allowed_ = true;
  QString trips_refused_why_;
  bool needs_localization_ = false;
  slam::TrackingState tracking_ = slam::TrackingState::kInitializing;
  QElapsedTimer lost_since_;
  nav::Mission last_mission_;
  std::mutex map_mutex_;  // guards what follows (the engine's and the GUI thread)
  std::shared_ptr<const OccupancyGrid> last_map_;  // the snapshot's, before the edits
  Rigid2 last_map_from_odom_;
  EditedMap edited_;
};

/// Registers MissionStatus with Qt's meta-type system (idempotent).
void RegisterMissionMetaType();

}  // namespace classmate::gui

Q_DECLARE_METATYPE(classmate::nav::MissionStatus)
