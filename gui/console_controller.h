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
// Holding the runtime as a slam::SlamRuntime lets a session swap it: the
// map modes (mapping afresh, localization on a saved map, continuing one)
// are runtimes made by the MapSession's factory, and the map files are
// written by a MapJob off the GUI thread.

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>

#include "engine/common/rigid2.h"
#include "engine/nav/map_sidecar.h"
#include "engine/perception/yolo_detector.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_runtime.h"
#include "gui/map_session.h"
#include "gui/robot_link.h"
#include "gui/snapshot_bridge.h"

namespace classmate::world {
struct World;
}

namespace classmate::net {
class BuiltinRobot;
}

namespace classmate::cloud {
class CloudMapper;
struct CloudSnapshot;
}

namespace classmate::perception {
class LivePerception;
struct PerceptionSnapshot;
}

namespace classmate::gui {

class MapJob;
class NavigationSession;
class SiteAutosave;
class SiteDocument;
struct MapJobResult;
struct MapJobRequest;
class RedrawThrottle;
class RuntimeFeed;

class ConsoleController : public QObject {
  Q_OBJECT
 public:
  /// Makes a runtime (gui/map_session.h).
  using RuntimeFactory = gui::RuntimeFactory;
  /// Localization modes started from now on use seed 000's particle filter
  /// (localization::ParticleLocalizer) or, false, scan matching (slam::MapLocalizer).
  void SetParticleLocalizer(bool on) { config_.localization_particle_filter = on; }
  /// Live mapping (slam::OnlineSlam) with `config`.
  static RuntimeFactory OnlineMapping(const slam::SlamConfig& config = {}) { return MappingRuntime(config); }

  explicit ConsoleController(QObject* parent = nullptr);
  ~ConsoleController() override;  ///< stops the session: link, then engine, then robot

  /// Loads a world file: the built-in robot's room and the ground-truth
  /// overlay. A running built-in robot restarts in it (mapping afresh).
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

  /// The runtime that sessions started afterwards use (and ReplaceRuntime),
  /// until the next map mode change.
  void SetRuntimeFactory(RuntimeFactory factory);
  /// Swaps the running session's runtime for a new one from the factory: the
  /// new one is made first (if that fails the old one stays), then the link
  /// feeds it instead, the old one is destroyed (after a map job exporting
  /// it) and its snapshots still queued are dropped. The new runtime is
  /// anchored at the latest pose. No-op without a session.
  void ReplaceRuntime();

  // ---- Maps: the Map menu and the mode toolbar call these. ----------------
  /// The mode, the map it runs on, its file and unsaved changes.
  const MapSession& maps() const { return maps_; }
  slam::SlamMode mode() const { return maps_.mode(); }
  /// Mapping afresh (a running session's engine is replaced). False (and
  /// errorOccurred) while a map job runs.
  bool NewMap();
  /// Reads a map file (.cmap or map_server .yaml) off the GUI thread, then
  /// switches to `mode` on it: kLocalization, or kContinueMapping (a .cmap).
  /// Without a session the next one starts so. Returns at once (false, and
  /// errorOccurred, if it cannot start: a job runs, or kMapping): mapOpened()
  /// or errorOccurred() follow. A bad file, or a mode it cannot do, is an
  /// errorOccurred naming the file, and the mode and map stay as they were.
  bool OpenMap(const QString& path, slam::SlamMode mode, bool navigate = false);
  /// Saves the map as `path` (.cmap, with .yaml + .pgm beside it; empty: the
  /// map's file) off the GUI thread: the engine's map exported (mapping goes
  /// on), or the map localized on. Returns at once: mapSaved() or
  /// errorOccurred() follow, and a failure changes nothing.
  bool SaveMap(const QString& path = {});
  /// There is a map to save (a map_server map localized on has no graph).
  bool CanSave() const;
  /// The mode switch: kMapping is NewMap; kLocalization is on the map opened,
  /// or on the current SLAM map exported on the spot (off the GUI thread;
  /// the switch follows); kContinueMapping is on the map localized on (an archive).
  bool SwitchMode(slam::SlamMode mode);
  bool CanSwitchTo(slam::SlamMode mode) const;
  /// Navigation mode: localization on the map (as kLocalization: the map
  /// opened, or the one being built exported on the spot) with trips
  /// allowed once the robot has found its place. In plain localization
  /// trips are refused; mapping allows them (on the map as it grows).
  bool SwitchToNavigation();
  bool CanSwitchToNavigation() const;
  bool navigating() const { return maps_.navigation(); }
  /// A map file is read or saved, or the map exported.
  bool mapBusy() const;
  MapActivity mapActivity() const;

  bool hasSession() const { return link_ != nullptr; }
  bool builtinRobotRunning() const { return builtin_ != nullptr; }
  /// The built-in robot (null without one): its ground truth, for tests.
  const net::BuiltinRobot* builtinRobot() const { return builtin_.get(); }
  /// Null without a session. Commands through link()->client() are thread-safe.
  RobotLink* link() const { return link_.get(); }
  /// The newest snapshot that reached the GUI thread (null before the first).
  std::shared_ptr<const slam::SlamSnapshot> latestSnapshot() const { return latest_; }
  /// Snapshots that reached the GUI thread in this session.
  std::uint64_t snapshotsArrived() const { return snapshots_arrived_; }
  /// The session's navigator (null without a session): goals, cancel, zones.
  NavigationSession* navigation() const { return navigation_.get(); }
  /// The teacher's places and zones on the current map (saved and opened
  /// with it; its zones go to the navigator as they change).
  SiteDocument* site() const { return site_; }
  /// The map or its places and zones have changes no file holds.
  bool unsavedChanges() const;
  /// Writes unsaved places and zones to `path` as they change (gui/site_autosave.h);
  /// armed once the window dealt with what a previous run left there.
  void EnableAutosave(const QString& path);
  /// Null until EnableAutosave.
  SiteAutosave* autosave() const { return autosave_; }
  /// The running runtime, for tests and the benchmark (widgets never call it).
  slam::SlamRuntime* runtime() const { return runtime_.get(); }
  /// The live 3D map (engine/cloud) newest cloud to reach the GUI thread (null before the first).
  std::shared_ptr<const cloud::CloudSnapshot> latestCloud() const { return latest_cloud_; }
  /// The session's cloud mapper (null without a session), for tests.
  cloud::CloudMapper* cloudMapper() const { return cloud_.get(); }
  /// The detector perception runs in sessions started from now on (an empty
  /// model path: none, obstacles from the laser and depth camera only). A
  /// model that cannot be loaded is reported (errorOccurred) and the session
  /// runs without it.
  void SetDetector(const perception::DetectorConfig& detector) { detector_ = detector; }
  /// Perception's newest result to reach the GUI thread (null before the first).
  std::shared_ptr<const perception::PerceptionSnapshot> latestPerception() const { return latest_perception_; }
  /// The session's perception (null without a session), for tests.
  perception::LivePerception* perception() const { return perception_.get(); }
  /// Writes the live 3D map as a PLY file (atomically). False (and errorOccurred) when it cannot.
  bool ExportCloud(const QString& path);
  /// Writes Nav2's keepout and speed masks of the zones on the current map
  /// (STEM_keepout.yaml …, SiteDocument::ExportMasks). False (and errorOccurred) when it cannot.
  bool ExportMasks(const QString& stem);

 signals:
  void worldChanged();
  /// A session started (a new link).
  void sessionStarted(QString endpoint);
  /// A runtime started, in a new session or a new mode (views clear what the
  /// previous one drew).
  void runtimeStarted();
  void sessionStopped();
  /// The mode, the map, its file, its unsaved changes or mapBusy() changed.
  void mapStateChanged();
  void mapSaveStarted(QString path);
  /// The map was written (.cmap and map_server .yaml; the .pgm beside it).
  void mapSaved(QString native, QString ros_yaml);
  /// A map file was opened (for the recent maps).
  void mapOpened(QString path);
  /// The newest snapshot, at most 15 times a second.
  void snapshotReady(std::shared_ptr<const classmate::slam::SlamSnapshot> snapshot);
  /// The live 3D map, about once a second while it grows (and empty when a new map starts).
  void cloudReady(std::shared_ptr<const classmate::cloud::CloudSnapshot> cloud);
  /// Perception's result for each frame it perceived (at most 5 a second):
  /// the tracked obstacles, recognised, and the detector's boxes on the frame.
  void perceptionReady(std::shared_ptr<const classmate::perception::PerceptionSnapshot> result);
  /// The newest camera frame, at most 15 times a second.
  void cameraFrameReady(std::shared_ptr<const classmate::RgbdFrame> frame);
  void linkStateChanged(QString state, QString reason);
  void robotStatusChanged(classmate::gui::LiveStatus status);
  void robotEvent(QString severity, QString code, QString text);
  void errorOccurred(QString message);

 private:
  void Attach(std::unique_ptr<RobotLink> link, const Rigid2& map_from_base_at_start);
  /// The session's perception: its results go to the navigator (on its
  /// thread) and to the GUI thread.
  void StartPerception(std::uint64_t session);
  /// Makes a runtime with `factory` and feeds it instead of the running one.
  bool SwapRuntime(const RuntimeFactory& factory, const Rigid2& anchor);
  void StopRuntime();
  void RuntimeSwapped();
  /// Switches to `next` once its runtime runs (at once without a session).
  /// A localization runtime runs on the map with `edits` painted in (null: the site's).
  bool Apply(MapSession next, const std::vector<nav::MapEdit>* edits = nullptr);
  /// Localization runs on the map with the teacher's edits: they changed, so it starts again on it.
  void ApplyEditsToLocalization();
  bool RefuseWhileBusy();
  void OnMapJobFinished(const MapJobResult& result);
  void OnMapRead(const MapJobResult& result);
  /// The camera's keyframes of this map frame and the landmarks the map was
  /// opened with: what the job builds the map's visual landmarks from.
  void AddLandmarks(MapJobRequest* request) const;
  /// The navigator's trips as the mode allows them (NavigationSession::SetTripsAllowed).
  void UpdateTripPolicy();
  /// Where the robot is in the running runtime's map frame, as well as known.
  Rigid2 LatestPose() const;
  void Fail(const QString& message);

  std::unique_ptr<world::World> world_;
  QString world_path_;
  QString last_error_;
  std::uint64_t builtin_seed_ = 1;
  slam::SlamConfig config_;
  MapSession maps_;
  RuntimeFactory factory_;
  MapJob* job_ = nullptr;
  MapActivity job_purpose_ = MapActivity::kIdle;  // what the running (or last) job does
  std::uint64_t job_runtime_ = 0;  // the runtime_serial_ the job worked on
  int job_nodes_ = 0;              // that runtime's nodes when the job started
  QString job_path_;               // the file a job reads
  slam::SlamMode job_mode_ = slam::SlamMode::kLocalization;  // the mode asked for on it
  bool job_navigation_ = false;  // and navigation mode on it (an open or an export)
  // Declared so that they are destroyed (as Stop() stops them) link first,
  // then the feed and the runtime its io thread called, then the bridge the
  // runtime's thread emitted on, then the robot the link talked to.
  std::unique_ptr<net::BuiltinRobot> builtin_;
  std::unique_ptr<SnapshotBridge> bridge_;
  std::unique_ptr<slam::SlamRuntime> runtime_;
  // Fed by the feed and the runtime's snapshots; destroyed after both, before the link.
  std::unique_ptr<cloud::CloudMapper> cloud_;
  std::unique_ptr<RuntimeFeed> feed_;
  std::unique_ptr<RobotLink> link_;
  // Fed by the feed (io thread) and the runtime's snapshots; drives through
  // link_'s client. Stop() destroys it after the runtime, before the link.
  std::unique_ptr<NavigationSession> navigation_;
  // Fed by the feed and the runtime's snapshots; hands its results to
  // navigation_'s runtime. Stop() destroys it after the runtime, before navigation_.
  std::unique_ptr<perception::LivePerception> perception_;
  perception::DetectorConfig detector_;
  std::shared_ptr<const perception::PerceptionSnapshot> latest_perception_;
  RedrawThrottle* throttle_ = nullptr;
  SiteDocument* site_ = nullptr;
  SiteAutosave* autosave_ = nullptr;
  std::shared_ptr<const slam::SlamSnapshot> latest_;
  std::uint64_t snapshots_arrived_ = 0;
  std::shared_ptr<const cloud::CloudSnapshot> latest_cloud_;
  std::uint64_t session_serial_ = 0;  // counts the sessions: a cloud queued from an old one is dropped
  std::vector<nav::MapEdit> localization_edits_;  // the edits the localization runtime runs with
  QTimer* edits_timer_ = nullptr;
  std::uint64_t runtime_serial_ = 0;  // counts the runtimes started
  Rigid2 anchor_;
};

}  // namespace classmate::gui
