// The console on the built-in simulated robot: data flows from the robot over
// the real protocol into the SLAM engine (on the link's thread, not the GUI
// thread) and out to the views as snapshots, and commands flow back.

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <chrono>
#include <thread>

#include "engine/slam/online_slam.h"
#include "engine/world/world.h"
#include "gui/camera_view.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/safety_banner.h"
#include "gui/map_view_2d.h"
#include "gui/robot_link.h"
#include "gui_test_util.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;
using testing::Settle;

class LiveConsole : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<ConsoleController>();
    window_ = std::make_unique<MainWindow>(controller_.get(), kWorlds);
    window_->resize(1400, 800);
    window_->show();
    ASSERT_TRUE(controller_->OpenWorld(kWorlds + "/classroom.yaml"));
    ASSERT_TRUE(controller_->StartBuiltinRobot(7)) << controller_->lastError().toStdString();
    QObject::connect(controller_.get(), &ConsoleController::robotStatusChanged, window_.get(),
                     [this](const LiveStatus& s) { status_ = s; });
  }
  void TearDown() override {
    window_.reset();
    controller_.reset();  // stops link, engine and robot
  }
  Rigid2 Pose() const {
    const auto s = controller_->latestSnapshot();
    return s ? s->map_from_base : Rigid2(1e9, 1e9, 0.0);
  }

  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<MainWindow> window_;
  LiveStatus status_;
};

TEST_F(LiveConsole, SnapshotsFramesAndPoseReachTheViews) {
  ASSERT_TRUE(RunUntil([&] { return window_->mapView()->redraws() >= 3 && window_->cameraView() &&
                                    !window_->cameraView()->image().isNull(); },
                       20000))
      << "map redraws " << window_->mapView()->redraws() << ", snapshots " << controller_->snapshotsArrived();
  // The engine is anchored at the world's start: the map frame is the world frame.
  const Rigid2 start = controller_->world()->robot_start;
  EXPECT_NEAR(Pose().x, start.x, 0.05);
  EXPECT_NEAR(Pose().y, start.y, 0.05);
  EXPECT_NEAR(Pose().theta, start.theta, 0.03);
  testing::Shoot(window_.get(), "live_classroom");
  const QImage& image = window_->cameraView()->image();
  const auto r = testing::CheckNotUniform(image, image.rect());
  EXPECT_TRUE(r.ok) << r.why;
}

TEST_F(LiveConsole, VelocityCommandsMoveTheRobotOnScreen) {
  ASSERT_TRUE(RunUntil([&] { return status_.lease_held_by_me && controller_->latestSnapshot(); }, 20000))
      << "lease never granted or no snapshot";
  const Rigid2 before = Pose();
  // Forward at 0.25 m/s, commands at 20 Hz as the teleop sends them, until
  // the SLAM pose has gone 0.2 m (or 10 s pass: a loaded machine is slow).
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 10000 && Between(before, Pose()).translation().x() < 0.2) {
    controller_->link()->client().SendVelocity(0.25, 0.0);
    Settle(50);
  }
  controller_->link()->client().SendVelocity(0.0, 0.0);
  // Stopped: the pose settles (two snapshots 300 ms apart agree).
  Rigid2 settled = Pose();
  ASSERT_TRUE(RunUntil([&] {
    const Rigid2 now = Pose();
    const bool still = Between(settled, now).translation().norm() < 0.003;
    settled = now;
    if (!still) Settle(300);
    return still && controller_->latestSnapshot();
  }, 10000));
  const Eigen::Vector2d moved = Between(before, Pose()).translation();
  EXPECT_GT(moved.x(), 0.18) << "robot did not move forward";
  EXPECT_LT(moved.x(), 0.45) << "robot did not stop";
  EXPECT_LT(std::abs(moved.y()), 0.05);
}

TEST_F(LiveConsole, OpeningAnotherWorldRestartsTheBuiltinRobotAndTheMapThere) {
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() >= 1; }, 20000));
  ASSERT_TRUE(controller_->OpenWorld(kWorlds + "/maze.yaml")) << controller_->lastError().toStdString();
  ASSERT_TRUE(controller_->builtinRobotRunning());
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() >= 2; }, 20000));
  const Rigid2 start = controller_->world()->robot_start;
  EXPECT_NEAR(Pose().x, start.x, 0.05);
  EXPECT_NEAR(Pose().y, start.y, 0.05);
  EXPECT_LT(controller_->latestSnapshot()->stats.scans, 100) << "the classroom's map carried over";
}

TEST_F(LiveConsole, EstopLatchesAndStopsTheRobot) {
  // Judged by the wheels (odometry), not by the SLAM estimate, which wanders
  // by a centimetre or so while the robot stands still.
  Rigid2 odom;
  int readings = 0;
  QObject::connect(controller_->link(), &RobotLink::odometryReceived, window_.get(),
                   [&](const OdometryReading& o) {
                     odom = o.odom_from_base;
                     ++readings;
                   });
  ASSERT_TRUE(RunUntil([&] { return status_.lease_held_by_me && readings > 0; }, 20000));
  controller_->link()->client().EngageEstop("test");
  ASSERT_TRUE(RunUntil([&] { return status_.estop_latched; }, 5000));
  const Rigid2 before = odom;
  const int readings_before = readings;
  for (int i = 0; i < 15; ++i) {
    controller_->link()->client().SendVelocity(0.3, 0.0);
    Settle(50);
  }
  // Judge on readings that came after the commands.
  ASSERT_TRUE(RunUntil([&] { return readings >= readings_before + 40; }, 10000));
  EXPECT_LT(Between(before, odom).translation().norm(), 0.01);
  EXPECT_TRUE(status_.estop_latched);
  // The banner says so in plain words, red, above the map.
  ASSERT_TRUE(RunUntil([&] { return window_->safetyBanner()->isVisible(); }, 3000));
  EXPECT_EQ(window_->safetyBanner()->alert(), SafetyBanner::Alert::kEstop);
  EXPECT_TRUE(window_->safetyBanner()->text().contains("emergency stop")) << window_->safetyBanner()->text().toStdString();
  testing::Shoot(window_.get(), "estop_banner");
}

// The engine is fed on the link's io thread: a GUI thread that does not
// return to its event loop for 2 s does not stop the engine from mapping.
TEST_F(LiveConsole, BusyGuiThreadDoesNotDelayTheEngine) {
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() >= 3; }, 20000));
  const int before = controller_->runtime()->LatestSnapshot()->stats.scans;
  const std::uint64_t arrived = controller_->snapshotsArrived();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the stimulus: a blocked GUI thread
  const int during = controller_->runtime()->LatestSnapshot()->stats.scans - before;
  EXPECT_EQ(controller_->snapshotsArrived(), arrived) << "snapshots reached the GUI thread while it was blocked?";
  EXPECT_GE(during, 8) << "the engine processed " << during << " scans in 2 s with the GUI thread blocked";
  // What queued up meanwhile is drawn once, as the newest snapshot only:
  // no more than one redraw per 1/15 s follows (plus the first at once).
  const std::uint64_t redraws = window_->mapView()->redraws();
  QElapsedTimer t;
  t.start();
  Settle(300);
  const double limit = 2.0 + static_cast<double>(t.elapsed()) * 15.0 / 1000.0;
  EXPECT_LE(static_cast<double>(window_->mapView()->redraws() - redraws), limit);
}

TEST_F(LiveConsole, ReplacingTheRuntimeStartsAFreshMapAndDropsTheOldSnapshots) {
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() >= 20; }, 30000));
  controller_->ReplaceRuntime();
  ASSERT_NE(controller_->runtime(), nullptr);
  EXPECT_EQ(controller_->latestSnapshot(), nullptr);
  ASSERT_TRUE(RunUntil([&] { return controller_->latestSnapshot() != nullptr; }, 20000));
  // Every snapshot from now on is the new runtime's: it started counting
  // again, so none shows more scans than the new runtime has processed (an
  // old one would, until the new runtime caught up).
  for (int i = 0; i < 5; ++i) {
    const auto s = controller_->latestSnapshot();
    const int processed = controller_->runtime()->LatestSnapshot()->stats.scans;
    EXPECT_LE(s->stats.scans, processed) << "an old runtime's snapshot reached the views";
    const auto seen = controller_->snapshotsArrived();
    RunUntil([&] { return controller_->snapshotsArrived() > seen; }, 5000);
  }
  // The new map is anchored where the robot was: still at the world's start.
  EXPECT_NEAR(Pose().x, controller_->world()->robot_start.x, 0.05);
}

}  // namespace
}  // namespace classmate::gui
