#include "gui/console_controller.h"

#include "gui/navigation_session.h"
#include "gui/site_autosave.h"
#include "gui/site_document.h"

#include <QFileInfo>
#include <exception>
#include <new>

#include "engine/cloud/cloud_mapper.h"
#include "engine/io/ply_file.h"
#include "engine/perception/live_perception.h"
#include "engine/world/world.h"
#include "engine/world/world_loader.h"
#include "gui/map_job.h"
#include "gui/redraw_throttle.h"
#include "gui/runtime_feed.h"
#include "net/builtin_robot.h"

namespace classmate::gui {

ConsoleController::ConsoleController(QObject* parent)
    : QObject(parent),
      factory_(maps_.Factory(config_)),
      job_(new MapJob(this)),
      throttle_(new RedrawThrottle(15.0, this)),
      site_(new SiteDocument(this)) {
  RegisterSnapshotMetaType();
  connect(throttle_, &RedrawThrottle::snapshotDue, this, &ConsoleController::snapshotReady);
  connect(throttle_, &RedrawThrottle::frameDue, this, &ConsoleController::cameraFrameReady);
  connect(job_, &MapJob::finished, this, &ConsoleController::OnMapJobFinished);
  // Localization starts again on the edited map once the edits rest (a brush
  // stroke is many changes; a new runtime for each would be wasted).
  edits_timer_ = new QTimer(this);
  edits_timer_->setSingleShot(true);
  edits_timer_->setInterval(400);
  connect(edits_timer_, &QTimer::timeout, this, &ConsoleController::ApplyEditsToLocalization);
  connect(site_, &SiteDocument::changed, this, [this] {
    if (navigation_) {
      navigation_->SetZones(site_->site().zones);
      navigation_->SetMapEdits(site_->site().edits);
    }
    if (maps_.mode() == slam::SlamMode::kLocalization && site_->site().edits != localization_edits_) {
      edits_timer_->start();
    }
  });
  connect(site_->undoStack(), &QUndoStack::cleanChanged, this, &ConsoleController::mapStateChanged);
}

void ConsoleController::EnableAutosave(const QString& path) {
  delete autosave_;
  autosave_ = new SiteAutosave(site_, path, this);
  autosave_->SetMapFile(maps_.file());
  connect(this, &ConsoleController::mapStateChanged, autosave_, [this] { autosave_->SetMapFile(maps_.file()); });
}

bool ConsoleController::unsavedChanges() const { return maps_.unsaved() || site_->unsaved(); }

ConsoleController::~ConsoleController() { Stop(); }

void ConsoleController::Fail(const QString& message) {
  last_error_ = message;
  emit errorOccurred(message);
}

bool ConsoleController::OpenWorld(const QString& path) {
  std::unique_ptr<world::World> loaded;
  try {
    loaded = std::make_unique<world::World>(world::LoadWorldFile(path.toStdString()));
  } catch (const world::WorldFormatError& e) {  // names file, line and field
    Fail(tr("Could not open the world: %1").arg(QString::fromStdString(e.what())));
    return false;
  } catch (const std::bad_alloc&) {
    Fail(tr("Could not open the world %1: out of memory").arg(path));
    return false;
  } catch (const std::exception& e) {
    Fail(tr("Could not open the world %1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  last_error_.clear();
  const bool restart_builtin = builtin_ != nullptr;
  if (restart_builtin) {
    Stop();  // the robot's room is going away, and the map of it
    maps_.StartMapping();
    factory_ = maps_.Factory(config_);
    emit mapStateChanged();
  }
  world_ = std::move(loaded);
  world_path_ = QFileInfo(path).absoluteFilePath();
  emit worldChanged();
  if (restart_builtin) StartBuiltinRobot(builtin_seed_);
  return true;
}

bool ConsoleController::StartBuiltinRobot(std::uint64_t seed) {
  Stop();
  if (!world_) {
    Fail(tr("The built-in robot needs a world; open one first."));
    return false;
  }
  builtin_seed_ = seed;
  std::unique_ptr<net::BuiltinRobot> robot;
  try {
    robot = std::make_unique<net::BuiltinRobot>(*world_, seed);
  } catch (const std::exception& e) {
    Fail(tr("The built-in robot did not start: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  net::ClientConfig config;
  config.name = "classmate-console";
  config.port = robot->port();
  config.pairing_key = robot->pairing_key();
  config.acquire_lease = true;  // our own robot: this console drives it
  builtin_ = std::move(robot);
  // The simulated robot starts at the world's start pose: anchoring the map
  // there makes the map frame the world frame, so the ground truth overlays it.
  Attach(std::make_unique<RobotLink>(config), world_->robot_start);
  return hasSession();
}

void ConsoleController::ConnectToRobot(const net::ClientConfig& config, const Rigid2& map_from_base_at_start) {
  Stop();
  Attach(std::make_unique<RobotLink>(config), map_from_base_at_start);
}

void ConsoleController::Attach(std::unique_ptr<RobotLink> link, const Rigid2& map_from_base_at_start) {
  link_ = std::move(link);
  const std::uint64_t session = ++session_serial_;
  latest_cloud_.reset();
  cloud_ = std::make_unique<cloud::CloudMapper>([this, session](std::shared_ptr<const cloud::CloudSnapshot> c) {
    // The mapper's thread: on to the GUI thread (dropped there if the session has ended).
    QMetaObject::invokeMethod(
        this,
        [this, session, c = std::move(c)] {
          if (session != session_serial_ || !cloud_) return;
          latest_cloud_ = c;
          emit cloudReady(c);
        },
        Qt::QueuedConnection);
  });
  navigation_ = std::make_unique<NavigationSession>(&link_->client());
  navigation_->SetZones(site_->site().zones);
  navigation_->SetMapEdits(site_->site().edits);
  connect(link_.get(), &RobotLink::linkStateChanged, navigation_.get(),
          [nav = navigation_.get()](const QString& state, const QString&) { nav->SetLinkUp(state == "connected"); });
  connect(link_.get(), &RobotLink::statusReceived, navigation_.get(), [nav = navigation_.get()](const LiveStatus& st) {
    nav->OnRobotStatus(st.estop_latched, st.estop_reason, st.mode == "protective stop");
  });
  UpdateTripPolicy();
  StartPerception(session);
  anchor_ = map_from_base_at_start;
  latest_.reset();
  snapshots_arrived_ = 0;
  throttle_->Clear();
  if (!SwapRuntime(factory_, anchor_)) {
    cloud_.reset();
    perception_.reset();
    navigation_.reset();
    link_.reset();
    builtin_.reset();
    return;
  }
  connect(link_.get(), &RobotLink::rgbdReceived, throttle_, &RedrawThrottle::OfferFrame);
  connect(link_.get(), &RobotLink::linkStateChanged, this, &ConsoleController::linkStateChanged);
  connect(link_.get(), &RobotLink::statusReceived, this, &ConsoleController::robotStatusChanged);
  connect(link_.get(), &RobotLink::eventReceived, this, &ConsoleController::robotEvent);
  emit sessionStarted(link_->endpoint());
  RuntimeSwapped();
  link_->Start();
}

void ConsoleController::StartPerception(std::uint64_t session) {
  latest_perception_.reset();
  nav::NavRuntime* nav = navigation_ ? &navigation_->runtime() : nullptr;
  perception::LivePerceptionOptions options;
  options.detector = detector_;
  perception_ = std::make_unique<perception::LivePerception>(
      [this, session, nav](std::shared_ptr<const perception::PerceptionSnapshot> p) {
        // The perception thread: what it recognised goes to the navigator at
        // once, then on to the GUI thread (dropped there if the session has ended).
        if (nav != nullptr) {
          std::vector<nav::RecognisedObstacle> recognised;
          for (const perception::Obstacle& o : p->obstacles) {
            if (o.cls < 0) continue;  // not recognised: the navigator judges it by its laser track
            nav::RecognisedObstacle r;
            r.position = o.centre2d();
            r.velocity = o.velocity;
            r.radius = 0.5 * o.size().head<2>().maxCoeff();
            r.person = p->IsPerson(o);
            r.stamp = p->stamp;
            recognised.push_back(r);
          }
          nav->SetRecognised(recognised);
        }
        QMetaObject::invokeMethod(
            this,
            [this, session, p = std::move(p)] {
              if (session != session_serial_ || !perception_) return;
              latest_perception_ = p;
              emit perceptionReady(p);
            },
            Qt::QueuedConnection);
      },
      options);
  if (!perception_->detector_error().empty()) {
    Fail(tr("The obstacle detector is off (%1); obstacles are still found with the laser and the depth camera.")
             .arg(QString::fromStdString(perception_->detector_error())));
  }
}

bool ConsoleController::SwapRuntime(const RuntimeFactory& factory, const Rigid2& anchor) {
  // The new runtime first: if it cannot start, the running one stays.
  auto bridge = std::make_unique<SnapshotBridge>();
  std::unique_ptr<slam::SlamRuntime> runtime;
  try {
    // The navigator sees every snapshot on the engine's thread, before the
    // GUI thread (which may be busy) does.
    slam::SnapshotCallback to_gui = bridge->callback();
    NavigationSession* nav = navigation_.get();
    cloud::CloudMapper* cloud = cloud_.get();
    perception::LivePerception* perceive = perception_.get();
    runtime = factory(
        [to_gui, nav, cloud, perceive](const std::shared_ptr<const slam::SlamSnapshot>& snapshot) {
          if (nav != nullptr && snapshot) nav->OnSnapshot(*snapshot);
          if (cloud != nullptr && snapshot) cloud->OnSnapshot(snapshot);
          if (perceive != nullptr && snapshot) perceive->OnSnapshot(snapshot);
          to_gui(snapshot);
        },
        anchor);
  } catch (const std::exception& e) {  // e.g. slam::ConfigError, an empty map
    Fail(tr("The SLAM engine did not start: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  StopRuntime();
  connect(bridge.get(), &SnapshotBridge::snapshotArrived, this,
          [this](std::shared_ptr<const slam::SlamSnapshot> snapshot) {
            latest_ = snapshot;
            ++snapshots_arrived_;
            if (navigation_) navigation_->OnTracking(snapshot->tracking);
            if (maps_.Observe(*snapshot)) emit mapStateChanged();
            throttle_->OfferSnapshot(std::move(snapshot));
          });
  bridge_ = std::move(bridge);
  runtime_ = std::move(runtime);
  ++runtime_serial_;
  maps_.RuntimeStarted();
  latest_.reset();
  throttle_->Clear();
  feed_ = std::make_unique<RuntimeFeed>(runtime_.get(), navigation_ ? &navigation_->runtime() : nullptr,
                                       cloud_.get(), perception_.get());
  link_->SetSensorSink(feed_.get());
  return true;
}

// After a runtime started: the views clear, then draw the saved map at once
// (the engine's first snapshot comes with the first scan).
void ConsoleController::RuntimeSwapped() {
  emit runtimeStarted();
  if (auto opening = maps_.OpeningSnapshot(anchor_)) {
    latest_ = opening;
    emit snapshotReady(std::move(opening));
  }
}

void ConsoleController::StopRuntime() {
  job_->Wait();      // a job exporting the runtime finishes first
  if (link_) link_->SetSensorSink(nullptr);  // the io thread no longer calls the feed
  feed_.reset();
  runtime_.reset();  // joins the engine's threads: no callback after this
  bridge_.reset();   // drops its snapshots still queued to the GUI thread
}

// The engine's newest pose (the GUI's trails it by a redraw), carried on by
// the odometry since: where the robot is now.
Rigid2 ConsoleController::LatestPose() const {
  const std::shared_ptr<const slam::SlamSnapshot> engine = runtime_ ? runtime_->LatestSnapshot() : nullptr;
  if (engine) {
    const std::optional<Rigid2> odom = feed_ ? feed_->odom_from_base() : std::nullopt;
    return odom ? engine->map_from_odom * *odom : engine->map_from_base;
  }
  return latest_ ? latest_->map_from_base : anchor_;  // the opening snapshot, or the session's anchor
}

void ConsoleController::ReplaceRuntime() {
  if (!link_) return;
  anchor_ = LatestPose();
  if (SwapRuntime(factory_, anchor_)) RuntimeSwapped();
}

void ConsoleController::SetRuntimeFactory(RuntimeFactory factory) { factory_ = std::move(factory); }

bool ConsoleController::ExportMasks(const QString& stem) {
  const OccupancyGrid* map = latest_ && latest_->map ? latest_->map.get() : maps_.grid().get();
  const QString error = map ? site_->ExportMasks(stem, *map) : tr("there is no map to put the masks on");
  if (!error.isEmpty()) {
    Fail(tr("Could not export the masks: %1").arg(error));
    return false;
  }
  return true;
}

bool ConsoleController::ExportCloud(const QString& path) {
  if (!latest_cloud_ || !latest_cloud_->points || latest_cloud_->points->empty()) {
    Fail(tr("There is no 3D map to export yet: the camera has not seen the room."));
    return false;
  }
  try {
    io::WritePly(path.toStdString(), *latest_cloud_->points);
  } catch (const std::exception& e) {
    Fail(tr("Could not export the 3D map: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  return true;
}

void ConsoleController::Stop() {
  const bool had_session = link_ != nullptr;
  if (link_) link_->Stop();  // joins the io thread: no more readings
  StopRuntime();
  cloud_.reset();       // after the feed and the runtime that fed it
  latest_cloud_.reset();
  perception_.reset();  // after what fed it, before the navigator it feeds
  latest_perception_.reset();
  navigation_.reset();  // after what fed it, before the client it drives through
  link_.reset();
  builtin_.reset();  // after the link that talked to it
  throttle_->Clear();
  latest_.reset();
  if (had_session) emit sessionStopped();
}

}  // namespace classmate::gui
