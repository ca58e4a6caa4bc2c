// The console on the built-in simulated robot: data flows from the robot to
// the views over the real protocol, and commands flow back.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <functional>

#include "engine/world/world.h"
#include "gui/camera_view.h"
#include "gui/live_session.h"
#include "gui/main_window.h"
#include "gui/robot_link.h"
#include "gui/screenshot.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

const QString kWorlds = QStringLiteral(CLASSMATE_RESOURCES_DIR "/worlds");
const QString kShots = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/screenshots");

// Runs the event loop until `done` holds or `ms` pass; returns `done()`.
bool RunUntil(const std::function<bool()>& done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

class LiveConsole : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(kWorlds);
    window_->resize(1400, 800);
    window_->show();
    ASSERT_TRUE(window_->OpenWorld(kWorlds + "/classroom.yaml"));
    ASSERT_TRUE(window_->StartBuiltinRobot(7)) << window_->lastError().toStdString();
    status_ = connect_status();
  }
  void TearDown() override {
    window_->DetachRobot();
    window_.reset();
  }
  std::shared_ptr<LiveStatus> connect_status() {
    auto last = std::make_shared<LiveStatus>();
    QObject::connect(window_->robotLink(), &RobotLink::statusReceived, window_.get(),
                     [last](const LiveStatus& s) { *last = s; });
    return last;
  }

  std::unique_ptr<MainWindow> window_;
  std::shared_ptr<LiveStatus> status_;
};

TEST_F(LiveConsole, ScansFramesAndPoseReachTheViews) {
  LiveSession* live = window_->liveSession();
  ASSERT_TRUE(RunUntil([&] { return live->scans() >= 3 && live->frames() >= 2; }, 15000))
      << "scans " << live->scans() << ", frames " << live->frames();
  const Rigid2 start = window_->currentWorld()->robot_start;
  EXPECT_NEAR(live->map_from_base().x, start.x, 0.05);
  EXPECT_NEAR(live->map_from_base().y, start.y, 0.05);
  RunUntil([] { return false; }, 300);  // one more redraw
  QDir().mkpath(kShots);
  const QImage shot = GrabWindow(window_.get());
  SavePngAtomically(shot, kShots + "/live_classroom.png");
  CameraView* camera = window_->cameraView();
  ASSERT_NE(camera, nullptr);
  ASSERT_FALSE(camera->image().isNull());
  const auto r = testing::CheckNotUniform(camera->image(), camera->image().rect());
  EXPECT_TRUE(r.ok) << r.why;
}

TEST_F(LiveConsole, VelocityCommandsMoveTheRobotOnScreen) {
  ASSERT_TRUE(RunUntil([&] { return status_->lease_held_by_me; }, 15000)) << "lease never granted";
  LiveSession* live = window_->liveSession();
  const Rigid2 before = live->map_from_base();
  // Forward at 0.25 m/s, commands at 20 Hz as the teleop sends them, until
  // the robot has gone 0.2 m (or 10 s pass: a loaded machine is slow).
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 10000 && Between(before, live->map_from_base()).translation().x() < 0.2) {
    window_->robotLink()->client().SendVelocity(0.25, 0.0);
    RunUntil([] { return false; }, 50);
  }
  window_->robotLink()->client().SendVelocity(0.0, 0.0);
  RunUntil([] { return false; }, 600);
  const Rigid2 after = live->map_from_base();
  const Eigen::Vector2d moved = Between(before, after).translation();
  EXPECT_GT(moved.x(), 0.18) << "robot did not move forward";
  EXPECT_LT(moved.x(), 0.45) << "robot did not stop";
  EXPECT_LT(std::abs(moved.y()), 0.05);
}

TEST_F(LiveConsole, OpeningAnotherWorldRestartsTheBuiltinRobotThere) {
  ASSERT_TRUE(RunUntil([&] { return window_->liveSession()->scans() >= 1; }, 15000));
  ASSERT_TRUE(window_->OpenWorld(kWorlds + "/maze.yaml")) << window_->lastError().toStdString();
  status_ = connect_status();
  LiveSession* live = window_->liveSession();
  ASSERT_NE(live, nullptr);
  ASSERT_TRUE(RunUntil([&] { return live->scans() >= 2; }, 15000));
  const Rigid2 start = window_->currentWorld()->robot_start;
  EXPECT_NEAR(live->map_from_base().x, start.x, 0.05);
  EXPECT_NEAR(live->map_from_base().y, start.y, 0.05);
}

TEST_F(LiveConsole, EstopLatchesAndStopsTheRobot) {
  ASSERT_TRUE(RunUntil([&] { return status_->lease_held_by_me; }, 15000));
  window_->robotLink()->client().EngageEstop("test");
  ASSERT_TRUE(RunUntil([&] { return status_->estop_latched; }, 5000));
  LiveSession* live = window_->liveSession();
  const Rigid2 before = live->map_from_base();
  for (int i = 0; i < 15; ++i) {
    window_->robotLink()->client().SendVelocity(0.3, 0.0);
    RunUntil([] { return false; }, 50);
  }
  RunUntil([] { return false; }, 300);
  EXPECT_LT(Between(before, live->map_from_base()).translation().norm(), 0.01);
  EXPECT_TRUE(status_->estop_latched);
}

}  // namespace
}  // namespace classmate::gui
