// Screenshot tests of the console under Xvfb, with no robot: the window is
// rendered off the real widgets, the world's ground truth shown, and its
// pixels are compared with the world's geometry.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/robot_link.h"
#include "gui/safety_banner.h"
#include "gui/map_view_2d.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"
#include "gui_test_util.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using testing::CheckMapPixels;
using testing::CheckNotUniform;
using testing::kShots;
using testing::kWorlds;
using testing::Settle;

QImage Shoot(MainWindow* window, const QString& name) {
  Settle();
  return testing::Shoot(window, name);
}

using testing::SamplePoints;

// The world alone, as `classmate-console --no-robot` shows it: the ground
// truth on, opaque (there is no SLAM map under it).
class ConsoleScreenshot : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<ConsoleController>();
    window_ = std::make_unique<MainWindow>(controller_.get(), kWorlds);
    window_->resize(1400, 800);
    window_->show();
    window_->SetGroundTruthVisible(true);
  }
  void TearDown() override {
    window_.reset();  // before the controller it draws
    controller_.reset();
  }
  bool OpenWorld(const QString& path) { return controller_->OpenWorld(path); }
  std::string lastError() const { return controller_->lastError().toStdString(); }

  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ConsoleScreenshot, MapViewShowsWallsWhereTheWorldHasThem) {
  ASSERT_TRUE(OpenWorld(kWorlds + "/classroom.yaml")) << lastError();
  const QImage shot = Shoot(window_.get(), "classroom");
  std::vector<QPoint> walls, free;
  SamplePoints(window_.get(), &walls, &free);
  ASSERT_GE(walls.size(), 20u);
  ASSERT_GE(free.size(), 20u);
  const auto map = CheckMapPixels(shot, walls, free, /*max_misses=*/1);
  std::printf("map check: %s\n", map.why.c_str());
  EXPECT_TRUE(map.ok) << map.why;
  const QRect scene(window_->sceneView()->mapTo(window_.get(), QPoint(0, 0)),
                    window_->sceneView()->size());
  const auto s3d = CheckNotUniform(shot, scene);
  EXPECT_TRUE(s3d.ok) << s3d.why;
}

TEST_F(ConsoleScreenshot, BlankMapViewFailsTheCheck) {
  ASSERT_TRUE(OpenWorld(kWorlds + "/classroom.yaml"));
  window_->SetGroundTruthVisible(false);  // no robot, no SLAM map: nothing is drawn
  const QImage shot = Shoot(window_.get(), "classroom_blank_map");
  std::vector<QPoint> walls, free;
  SamplePoints(window_.get(), &walls, &free);
  const auto map = CheckMapPixels(shot, walls, free, 1);
  std::printf("map check on the blank view: %s\n", map.why.c_str());
  EXPECT_FALSE(map.ok);
}

TEST_F(ConsoleScreenshot, BlackImageFailsBothChecks) {
  ASSERT_TRUE(OpenWorld(kWorlds + "/classroom.yaml"));
  Settle();
  QImage black(window_->size(), QImage::Format_RGB32);
  black.fill(Qt::black);
  std::vector<QPoint> walls, free;
  SamplePoints(window_.get(), &walls, &free);
  EXPECT_FALSE(CheckMapPixels(black, walls, free, 1).ok);
  EXPECT_FALSE(CheckNotUniform(black, black.rect()).ok);
}

TEST_F(ConsoleScreenshot, EveryShippedWorldRenders) {
  int n = 0;
  for (const QFileInfo& f : QDir(kWorlds).entryInfoList({"*.yaml"}, QDir::Files)) {
    SCOPED_TRACE(f.fileName().toStdString());
    ASSERT_TRUE(OpenWorld(f.absoluteFilePath())) << lastError();
    const QImage shot = Shoot(window_.get(), "world_" + f.completeBaseName());
    std::vector<QPoint> walls, free;
    SamplePoints(window_.get(), &walls, &free);
    const auto map = CheckMapPixels(shot, walls, free, 2);
    EXPECT_TRUE(map.ok) << map.why;
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST_F(ConsoleScreenshot, MalformedWorldShowsTheErrorAndKeepsThePreviousWorld) {
  ASSERT_TRUE(OpenWorld(kWorlds + "/classroom.yaml"));
  QDir().mkpath(kShots);
  const QString bad = kShots + "/malformed.yaml";
  QFile f(bad);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write("version: 1\nname: broken\nfloor: [[0,0],[3,0],[3,3]]\nwalls:\n"
          "  - {points: [[0,0],[3,0]], material: chrome}\nrobot: {start: [1,1]}\n");
  f.close();
  EXPECT_FALSE(OpenWorld(bad));
  const std::string error = lastError();
  EXPECT_NE(error.find("malformed.yaml:5"), std::string::npos) << error;
  EXPECT_NE(error.find("walls[0].material"), std::string::npos) << error;
  EXPECT_EQ(window_->bannerText().toStdString(), error);
  ASSERT_NE(controller_->world(), nullptr);
  EXPECT_EQ(controller_->world()->name, "Sunflower classroom");
  Shoot(window_.get(), "malformed_world_banner");
}

TEST_F(ConsoleScreenshot, TheWorldPickerNamesAWorldFromOutsideTheWorldsFolder) {
  QDir().mkpath(kShots);
  const QString copy = kShots + "/my_room.yaml";
  QFile::remove(copy);
  ASSERT_TRUE(QFile::copy(kWorlds + "/playroom.yaml", copy));
  ASSERT_TRUE(OpenWorld(copy)) << lastError();
  auto* picker = window_->findChild<QComboBox*>();
  ASSERT_NE(picker, nullptr);
  EXPECT_EQ(picker->currentText().toStdString(), "my_room");  // it read "classroom" before
  ASSERT_TRUE(OpenWorld(kWorlds + "/maze.yaml"));
  EXPECT_EQ(picker->currentText().toStdString(), "maze");
}

// The safety banner's words for each alert, the most serious first.
TEST(SafetyBannerAlerts, TheMostSeriousAlertShowsAndTheFirstConnectIsNoLoss) {
  SafetyBanner banner;
  banner.ShowLinkState("connecting", "");
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kNone);
  banner.ShowLinkState("connected", "");
  LiveStatus s;
  s.battery_fraction = 0.15f;
  banner.ShowStatus(s);
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kLowBattery);
  EXPECT_TRUE(banner.text().contains("15 %")) << banner.text().toStdString();
  s.mode = "protective stop";
  s.stop_reason = "obstacle 0.12 m ahead, 0.20 m needed";
  banner.ShowStatus(s);
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kProtectiveStop);
  EXPECT_TRUE(banner.text().contains("0.12 m ahead")) << banner.text().toStdString();
  banner.ShowLinkState("backing off", "connection refused");
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kLinkLost);
  s.estop_latched = true;
  s.estop_reason = "space bar";
  banner.ShowStatus(s);
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kEstop);
  EXPECT_TRUE(banner.text().contains("space bar"));
  banner.ShowLinkState("connected", "");
  s = LiveStatus{};
  banner.ShowStatus(s);
  EXPECT_EQ(banner.alert(), SafetyBanner::Alert::kNone);
  EXPECT_TRUE(banner.isHidden());
}

TEST(ConsoleCommandLine, ScreenshotOptionWritesThePngAndExitsZero) {
  QDir().mkpath(kShots);
  const QString out = kShots + "/cli_classroom.png";
  QFile::remove(out);
  QProcess console;
  // --no-robot shows the world's ground truth: walls where the world has them.
  console.start(QStringLiteral(CLASSMATE_CONSOLE_BINARY),
                {"--world", kWorlds + "/classroom.yaml", "--no-robot", "--screenshot", out, "--after", "0.5",
                 "--size", "1200x700"});
  ASSERT_TRUE(console.waitForFinished(60000));
  EXPECT_EQ(console.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(console.exitCode(), 0) << console.readAllStandardError().toStdString();
  const QImage shot(out);
  ASSERT_FALSE(shot.isNull());
  EXPECT_EQ(shot.size(), QSize(1200, 700));
  const auto r = CheckNotUniform(shot, shot.rect());
  EXPECT_TRUE(r.ok) << r.why;
  int wall_pixels = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width() / 2; ++x) wall_pixels += testing::IsColour(shot.pixel(x, y), palette::kWall, 10);
  EXPECT_GT(wall_pixels, 1000);
}

TEST(ConsoleCommandLine, UnwritableScreenshotPathFailsWithMessage) {
  QProcess console;
  console.start(QStringLiteral(CLASSMATE_CONSOLE_BINARY),
                {"--screenshot", "/nonexistent-dir/x.png", "--after", "0.2"});
  ASSERT_TRUE(console.waitForFinished(60000));
  EXPECT_EQ(console.exitCode(), 1);
  EXPECT_NE(console.readAllStandardError().indexOf("cannot write"), -1);
}

}  // namespace
}  // namespace classmate::gui
