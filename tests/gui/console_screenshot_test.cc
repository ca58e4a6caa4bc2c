// Screenshot tests of the console under Xvfb: the window is rendered off the
// real widgets and its pixels are compared with the world's geometry.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using testing::CheckMapPixels;
using testing::CheckNotUniform;

const QString kWorlds = QStringLiteral(CLASSMATE_RESOURCES_DIR "/worlds");
const QString kShots = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/screenshots");

void Settle(int ms = 400) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
}

QImage Shoot(MainWindow* window, const QString& name) {
  Settle();
  const QImage shot = GrabWindow(window);
  QDir().mkpath(kShots);
  EXPECT_EQ(SavePngAtomically(shot, kShots + "/" + name + ".png"), QString());
  return shot;
}

QPoint ToWindow(MainWindow* w, const Eigen::Vector2d& map_point) {
  const QPointF p = w->mapView()->MapToWidget(map_point);
  return w->mapView()->mapTo(w, p.toPoint());
}

// Wall samples: points along the middle line of every opaque wall segment,
// away from its ends. Free samples: floor cells whose whole 0.3 m
// neighbourhood is free in the ground-truth raster (children and places
// are drawn on top of the floor plan, so stay clear of them too).
void SamplePoints(MainWindow* w, std::vector<QPoint>* walls, std::vector<QPoint>* free) {
  const world::World& world = *w->currentWorld();
  for (const world::Solid& s : world.solids) {
    if (world.objects[s.object_id].cls != world::ObjectClass::kWall) continue;
    if (s.material != world::Material::kOpaque) continue;
    const double half = s.box.half_size.x() - 0.15;
    for (double t = -half; t <= half; t += 0.5) {
      walls->push_back(ToWindow(w, s.box.center + Eigen::Rotation2Dd(s.box.yaw) *
                                                     Eigen::Vector2d(t, 0.0)));
    }
  }
  const world::FloorPlan plan = world::RasterizeFloorPlan(world, 0.05);
  const int k = 3;
  for (int r = k; r < plan.limits.height - k; r += 7) {
    for (int c = k; c < plan.limits.width - k; c += 7) {
      bool clear = true;
      for (int dr = -k; dr <= k && clear; ++dr)
        for (int dc = -k; dc <= k && clear; ++dc) clear = plan.at(c + dc, r + dr) == world::FloorPlan::kFree;
      const Eigen::Vector2d p = plan.CellCenter(c, r);
      for (const auto& child : world.children)
        clear = clear && (p - child.waypoints.front()).norm() > child.radius + 0.2;
      const QPoint px = ToWindow(w, p);
      for (const auto& place : world.places) {
        // The dot and the name written to its right.
        const QPoint at = ToWindow(w, place.map_from_place.translation());
        clear = clear && !QRect(at.x() - 12, at.y() - 30, 230, 45).contains(px);
      }
      clear = clear && (p - world.robot_start.translation()).norm() > 0.5;
      if (clear) free->push_back(ToWindow(w, p));
    }
  }
}

class ConsoleScreenshot : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(kWorlds);
    window_->resize(1400, 800);
    window_->show();
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ConsoleScreenshot, MapViewShowsWallsWhereTheWorldHasThem) {
  ASSERT_TRUE(window_->OpenWorld(kWorlds + "/classroom.yaml")) << window_->lastError().toStdString();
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
  ASSERT_TRUE(window_->OpenWorld(kWorlds + "/classroom.yaml"));
  window_->mapView()->SetFloorPlanVisible(false);
  const QImage shot = Shoot(window_.get(), "classroom_blank_map");
  std::vector<QPoint> walls, free;
  SamplePoints(window_.get(), &walls, &free);
  const auto map = CheckMapPixels(shot, walls, free, 1);
  std::printf("map check on the blank view: %s\n", map.why.c_str());
  EXPECT_FALSE(map.ok);
}

TEST_F(ConsoleScreenshot, BlackImageFailsBothChecks) {
  ASSERT_TRUE(window_->OpenWorld(kWorlds + "/classroom.yaml"));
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
    ASSERT_TRUE(window_->OpenWorld(f.absoluteFilePath())) << window_->lastError().toStdString();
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
  ASSERT_TRUE(window_->OpenWorld(kWorlds + "/classroom.yaml"));
  QDir().mkpath(kShots);
  const QString bad = kShots + "/malformed.yaml";
  QFile f(bad);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write("version: 1\nname: broken\nfloor: [[0,0],[3,0],[3,3]]\nwalls:\n"
          "  - {points: [[0,0],[3,0]], material: chrome}\nrobot: {start: [1,1]}\n");
  f.close();
  EXPECT_FALSE(window_->OpenWorld(bad));
  const std::string error = window_->lastError().toStdString();
  EXPECT_NE(error.find("malformed.yaml:5"), std::string::npos) << error;
  EXPECT_NE(error.find("walls[0].material"), std::string::npos) << error;
  ASSERT_NE(window_->currentWorld(), nullptr);
  EXPECT_EQ(window_->currentWorld()->name, "Sunflower classroom");
  Shoot(window_.get(), "malformed_world_banner");
}

TEST(ConsoleCommandLine, ScreenshotOptionWritesThePngAndExitsZero) {
  QDir().mkpath(kShots);
  const QString out = kShots + "/cli_classroom.png";
  QFile::remove(out);
  QProcess console;
  console.start(QStringLiteral(CLASSMATE_CONSOLE_BINARY),
                {"--world", kWorlds + "/classroom.yaml", "--screenshot", out, "--after", "0.5",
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

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
