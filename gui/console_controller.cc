#include "gui/console_controller.h"

#include <QFileInfo>
#include <exception>
#include <new>

#include "engine/slam/online_slam.h"
#include "engine/world/world.h"
#include "engine/world/world_loader.h"
#include "gui/builtin_robot.h"
#include "gui/redraw_throttle.h"

namespace classmate::gui {

namespace {

// The link's io thread hands readings straight to the runtime (whose Add*
// calls are thread-safe and never block).
class RuntimeFeed final : public SensorSink {
 public:
  explicit RuntimeFeed(slam::SlamRuntime* runtime) : runtime_(runtime) {}
  void AddOdometry(const OdometryReading& reading) override { runtime_->AddOdometry(reading); }
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser) override {
    runtime_->AddScan(scan, base_from_laser);
  }

 private:
  slam::SlamRuntime* runtime_;
};

}  // namespace

ConsoleController::RuntimeFactory ConsoleController::OnlineMapping(const slam::SlamConfig& config) {
  return [config](slam::SnapshotCallback on_snapshot, const Rigid2& map_from_base_at_start) {
    slam::OnlineSlamOptions options;
    options.map_from_base_at_start = map_from_base_at_start;
    return std::unique_ptr<slam::SlamRuntime>(
        std::make_unique<slam::OnlineSlam>(config, std::move(on_snapshot), options));
  };
}

ConsoleController::ConsoleController(QObject* parent)
    : QObject(parent), factory_(OnlineMapping()), throttle_(new RedrawThrottle(15.0, this)) {
  RegisterSnapshotMetaType();
  connect(throttle_, &RedrawThrottle::snapshotDue, this, &ConsoleController::snapshotReady);
  connect(throttle_, &RedrawThrottle::frameDue, this, &ConsoleController::cameraFrameReady);
}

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
  if (restart_builtin) Stop();  // the robot's room is going away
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
  std::unique_ptr<BuiltinRobot> robot;
  try {
    robot = std::make_unique<BuiltinRobot>(*world_, seed);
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
  anchor_ = map_from_base_at_start;
  latest_.reset();
  snapshots_arrived_ = 0;
  throttle_->Clear();
  if (!StartRuntime(anchor_)) {
    link_.reset();
    builtin_.reset();
    return;
  }
  connect(link_.get(), &RobotLink::rgbdReceived, throttle_, &RedrawThrottle::OfferFrame);
  connect(link_.get(), &RobotLink::linkStateChanged, this, &ConsoleController::linkStateChanged);
  connect(link_.get(), &RobotLink::statusReceived, this, &ConsoleController::robotStatusChanged);
  connect(link_.get(), &RobotLink::eventReceived, this, &ConsoleController::robotEvent);
  emit sessionStarted(link_->endpoint());
  link_->Start();
}

bool ConsoleController::StartRuntime(const Rigid2& map_from_base_at_start) {
  bridge_ = std::make_unique<SnapshotBridge>();
  connect(bridge_.get(), &SnapshotBridge::snapshotArrived, this,
          [this](std::shared_ptr<const slam::SlamSnapshot> snapshot) {
            latest_ = snapshot;
            ++snapshots_arrived_;
            throttle_->OfferSnapshot(std::move(snapshot));
          });
  try {
    runtime_ = factory_(bridge_->callback(), map_from_base_at_start);
  } catch (const std::exception& e) {  // e.g. slam::ConfigError
    bridge_.reset();
    Fail(tr("The SLAM engine did not start: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  feed_ = std::make_unique<RuntimeFeed>(runtime_.get());
  link_->SetSensorSink(feed_.get());
  return true;
}

void ConsoleController::StopRuntime() {
  if (link_) link_->SetSensorSink(nullptr);  // the io thread no longer calls the feed
  feed_.reset();
  runtime_.reset();  // joins the engine's threads: no callback after this
  bridge_.reset();   // drops its snapshots still queued to the GUI thread
}

void ConsoleController::ReplaceRuntime() {
  if (!link_) return;
  const Rigid2 anchor = latest_ ? latest_->map_from_base : anchor_;
  StopRuntime();
  latest_.reset();
  throttle_->Clear();
  if (!StartRuntime(anchor)) return;
  emit sessionStarted(link_->endpoint());
}

void ConsoleController::SetRuntimeFactory(RuntimeFactory factory) { factory_ = std::move(factory); }

void ConsoleController::Stop() {
  const bool had_session = link_ != nullptr;
  if (link_) link_->Stop();  // joins the io thread: no more readings
  StopRuntime();
  link_.reset();
  builtin_.reset();  // after the link that talked to it
  throttle_->Clear();
  latest_.reset();
  if (had_session) emit sessionStopped();
}

}  // namespace classmate::gui
