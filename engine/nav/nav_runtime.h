#pragma once
// The navigator as the console (or a robot) runs it: its own thread steps
// the navigator at `control_rate_hz` on the newest pose — the SLAM map's
// map_from_odom times the newest odometry, so the pose moves at odometry
// rate between map updates — and sends each command through a callback (the
// console: an expiring velocity command under the control lease, so a
// frozen console stops the robot and the robot's safety layer keeps the
// last word). Inputs are thread-safe and never block for long; statuses go
// out through a second callback after every change and at 2 Hz.
//
// Link loss: while `SetLinkUp(false)`, nothing is sent and the mission
// waits (the robot's watchdog has stopped it); it resumes when the link
// returns within `link_grace`, else it ends as stopped ("link lost").

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <Eigen/Geometry>

#include "engine/nav/navigator.h"

namespace classmate::nav {

struct NavRuntimeOptions {
  double control_rate_hz = 20.0;
  double link_grace = 10.0;  ///< s a mission waits for a lost link
  bool start_thread = true;  ///< false: the caller calls StepOnce (tests, experiments)
};

class NavRuntime {
 public:
  using SendCommand = std::function<void(const Velocity2&)>;
  using PublishStatus = std::function<void(const MissionStatus&)>;

  NavRuntime(NavigatorConfig config, SendCommand send, PublishStatus publish, NavRuntimeOptions options = {});
  ~NavRuntime();  ///< stops the thread; a running mission is cancelled and a stop sent
  NavRuntime(const NavRuntime&) = delete;
  NavRuntime& operator=(const NavRuntime&) = delete;

  // Inputs, any thread.
  void SetMap(std::shared_ptr<const OccupancyGrid> map, const Rigid2& map_from_odom);
  void SetMapFromOdom(const Rigid2& map_from_odom);
  void SetZones(const ZoneSet& zones);
  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  /// An RGB-D frame for the depth layer; the newest is kept until the next
  /// cycle places it with the pose then and the LiDAR's mounting (its height
  /// is the depth layer's laser_height: the protocol's mounting is planar).
  void AddDepth(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& laser_from_camera);
  /// Perception's newest recognised obstacles (Navigator::SetRecognised).
  void SetRecognised(const std::vector<RecognisedObstacle>& recognised);
  void SetLinkUp(bool up);

  /// Starts a mission on the control thread; the refusal of an unreachable
  /// goal comes back at once.
  MissionStatus Start(const Mission& mission);
  void Cancel();
  void OnRobotStopped(const std::string& why);
  MissionStatus status() const;
  /// The cells the camera marks as obstacles now (the depth layer: what the
  /// laser does not see — low toys, table tops, overhangs), for the views.
  std::vector<DepthMark> CameraObstacles() const;
  /// The navigator's moving-obstacle list now: the laser's tracks labelled
  /// by recognition, and the people only recognition sees.
  std::vector<TrackedObstacle> Obstacles() const;

  /// One control cycle at `now` (s on a monotonic clock); the thread calls it.
  void StepOnce(double now);

 private:
  void Loop();
  std::optional<Rigid2> PoseLocked() const;
  void PublishLocked();

  NavRuntimeOptions options_;
  double laser_height_;  ///< m above the floor (the depth layer's laser_height); before navigator_, which takes the config
  SendCommand send_;
  PublishStatus publish_;

  mutable std::mutex mutex_;
  Navigator navigator_;
  std::shared_ptr<const OccupancyGrid> pending_map_;
  Rigid2 map_from_odom_;
  std::optional<OdometryReading> odometry_;
  std::vector<std::pair<LaserScan, Rigid2>> pending_scans_;  ///< with map_from_laser unknown until stepped
  std::shared_ptr<const RgbdFrame> pending_depth_;
  Eigen::Isometry3d laser_from_camera_ = Eigen::Isometry3d::Identity();
  Rigid2 base_from_laser_;  ///< from the newest scan
  bool link_up_ = true;
  double link_lost_at_ = -1.0;
  bool sent_stop_ = true;
  double last_publish_ = -1e9;

  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace classmate::nav
