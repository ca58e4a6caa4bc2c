#pragma once
// The console's composition root (no widget): it owns what a session is made
// of — the world the built-in robot runs in (also the ground truth the views
// may overlay), the built-in simulated robot, the robot link and the SLAM
// runtime — and hands what comes out to the widgets as signals. The window
// and its views only draw what they are given; none of them calls the engine.
//
//   robot link io thread --AddOdometry/AddScan--> SlamRuntime (its threads)
//   SlamRuntime --callback--> SnapshotBridge --queued--> RedrawThrottle
//     --(at most 15 Hz, newest only)--> snapshotReady() --> views, status line
//
// Holding the runtime as a slam::SlamRuntime lets a session swap it (live
// mapping now; localization on a saved map later) with ReplaceRuntime().

#include <QObject>
#include <QString>
#include <cstdint>
#include <functional>
#include <memory>

#include "engine/common/rigid2.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_runtime.h"
#include "gui/robot_link.h"
#include "gui/snapshot_bridge.h"

namespace classmate::world {
struct World;
}

namespace classmate::gui {

class BuiltinRobot;
class RedrawThrottle;

class ConsoleController : public QObject {
  Q_OBJECT
 public:
  /// Makes a runtime that calls `on_snapshot` (on its own thread) and anchors
  /// its map frame so that the robot is at `map_from_base_at_start` at the first scan.
  using RuntimeFactory = std::function<std::unique_ptr<slam::SlamRuntime>(
      slam::SnapshotCallback on_snapshot, const Rigid2& map_from_base_at_start)>;
  /// Live mapping (slam::OnlineSlam) with `config`.
  static RuntimeFactory OnlineMapping(const slam::SlamConfig& config = {});

  explicit ConsoleController(QObject* parent = nullptr);
  ~ConsoleController() override;  ///< stops the session: link, then engine, then robot

  /// Loads a world file: the built-in robot's room and the ground-truth
  /// overlay. A running built-in robot restarts in it (with a fresh map).
  /// On failure errorOccurred() names file, line and field, and the previous world stays.
  bool OpenWorld(const QString& path);
  const world::World* world() const { return world_.get(); }
  /// The file world() was loaded from.
  QString worldPath() const { return world_path_; }
  QString lastError() const { return last_error_; }

  /// Runs the built-in simulated robot in the current world and drives it
  /// from this console; the map frame is the world's frame (the engine is
  /// anchored at the world's start pose). False (and errorOccurred) when it cannot.
  bool StartBuiltinRobot(std::uint64_t seed);
  /// Connects to another robot; no world is needed. `map_from_base_at_start`
  /// anchors the new map (identity: the map starts where the robot is).
  void ConnectToRobot(const net::ClientConfig& config, const Rigid2& map_from_base_at_start = {});
  /// Stops the link, the engine and the built-in robot, if any. Idempotent.
  void Stop();

  /// The runtime that sessions started afterwards use (and ReplaceRuntime).
  void SetRuntimeFactory(RuntimeFactory factory);
  /// Swaps the running session's runtime for a new one from the factory (a
  /// mode switch): the link stops feeding the old one, it is destroyed, and
  /// snapshots of it still queued are dropped. The new map is anchored at
  /// the latest pose. No-op without a session.
  void ReplaceRuntime();

  bool hasSession() const { return link_ != nullptr; }
  bool builtinRobotRunning() const { return builtin_ != nullptr; }
  /// Null without a session. Commands through link()->client() are thread-safe.
  RobotLink* link() const { return link_.get(); }
  /// The newest snapshot that reached the GUI thread (null before the first).
  std::shared_ptr<const slam::SlamSnapshot> latestSnapshot() const { return latest_; }
  /// Snapshots that reached the GUI thread in this session.
  std::uint64_t snapshotsArrived() const { return snapshots_arrived_; }
  /// The running runtime, for tests and the benchmark (widgets never call it).
  slam::SlamRuntime* runtime() const { return runtime_.get(); }

 signals:
  void worldChanged();
  /// A session started (views clear what the previous one drew).
  void sessionStarted(QString endpoint);
  void sessionStopped();
  /// The newest snapshot, at most 15 times a second.
  void snapshotReady(std::shared_ptr<const classmate::slam::SlamSnapshot> snapshot);
  /// The newest camera frame, at most 15 times a second.
  void cameraFrameReady(std::shared_ptr<const classmate::RgbdFrame> frame);
  void linkStateChanged(QString state, QString reason);
  void robotStatusChanged(classmate::gui::LiveStatus status);
  void robotEvent(QString severity, QString code, QString text);
  void errorOccurred(QString message);

 private:
  void Attach(std::unique_ptr<RobotLink> link, const Rigid2& map_from_base_at_start);
  bool StartRuntime(const Rigid2& map_from_base_at_start);
  void StopRuntime();
  void Fail(const QString& message);

  std::unique_ptr<world::World> world_;
  QString world_path_;
  QString last_error_;
  std::uint64_t builtin_seed_ = 1;
  RuntimeFactory factory_;
  // Declared so that they are destroyed (as Stop() stops them) link first,
  // then the feed and the runtime its io thread called, then the bridge the
  // runtime's thread emitted on, then the robot the link talked to.
  std::unique_ptr<BuiltinRobot> builtin_;
  std::unique_ptr<SnapshotBridge> bridge_;
  std::unique_ptr<slam::SlamRuntime> runtime_;
  std::unique_ptr<SensorSink> feed_;
  std::unique_ptr<RobotLink> link_;
  RedrawThrottle* throttle_ = nullptr;
  std::shared_ptr<const slam::SlamSnapshot> latest_;
  std::uint64_t snapshots_arrived_ = 0;
  Rigid2 anchor_;
};

}  // namespace classmate::gui
